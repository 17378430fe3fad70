#pragma once

#include <hmd_msgs/Plan.h>
#include <nav_msgs/Path.h>
#include <visualization_msgs/MarkerArray.h>

#include "hmd_planner/planning/planner.h"

namespace hmd_planner {

//! Plan result -> hmd_msgs/Plan (levels coarse -> fine, dense states, actions).
hmd_msgs::Plan toPlanMessage(const PlanResult& plan, const Planner& planner,
                             const std::string& frame_id, const ros::Time& stamp);
//! hmd_msgs/Plan -> plan result: levels, dense states, actions, start level, and `sized` for
//! HM-Diffuser's plans. Throws std::invalid_argument naming `where` and the field whose array
//! length disagrees with its dims.
PlanResult fromPlanMessage(const hmd_msgs::Plan& plan, const std::string& where);
//! The levels and actions a warm start needs, as an hmd_msgs/Plan (GetPlan's warm_start_plan).
hmd_msgs::Plan warmStartMessage(const WarmStart& warm);
//! The dense plan as a nav_msgs/Path, each state where the scene puts it (SceneAdapter::
//! planPoints; `origin`: the scene's anchor body at the plan's first state, see planAnchorBody).
nav_msgs::Path toPath(const hmd_msgs::Plan& plan, const hmd_sim::SceneAdapter& scene,
                      const Eigen::Vector3d& origin);
//! One namespace per level ("level_<k>"): a LINE_STRIP and a SPHERE_LIST of its states where the
//! scene puts them (Maze2D: positions; locomotion: the torso), coarser levels drawn larger, a
//! little higher and in distinct colours, preceded by a DELETEALL of the previous plan.
visualization_msgs::MarkerArray toLevelMarkers(const hmd_msgs::Plan& plan,
                                               const hmd_sim::SceneAdapter& scene,
                                               const Eigen::Vector3d& origin);

}  // namespace hmd_planner
