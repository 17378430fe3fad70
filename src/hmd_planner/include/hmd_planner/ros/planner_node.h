#pragma once

#include <hmd_msgs/GetPlan.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <mutex>

#include "hmd_planner/planning/planner.h"

namespace hmd_planner {

//! ROS wrapper over a Planner (Diffuser, HD or HM-Diffuser, as the model directory says).
//!
//! Private parameters: ~model_dir (required), ~sampler and ~steps (override the model's
//! defaults), ~candidates (0: the model's), ~threads (LibTorch threads, 2), ~frame_id (world).
//! Serves `get_plan` (hmd_msgs/GetPlan); publishes the latest plan on `plan` (hmd_msgs/Plan,
//! latched), `plan_path` (nav_msgs/Path) and `plan_levels` (MarkerArray, one namespace per
//! level, where the scene puts each state: for locomotion the torso, placed from the simulator's
//! tf of the torso at the time of the request since the observation leaves its x out). A bad
//! request answers success=false with a message naming the problem and changes nothing; requests
//! from concurrent clients are answered one after another.
class PlannerNode {
 public:
  PlannerNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  //! Loads the model directory; false (after a ROS_FATAL naming the file) when it is missing or
  //! does not match.
  bool init();

 private:
  bool onGetPlan(hmd_msgs::GetPlan::Request& req, hmd_msgs::GetPlan::Response& res);
  //! The scene's anchor body in ~frame_id now (zero when the scene needs none or tf has none
  //! yet: the plan is then drawn from the origin).
  Eigen::Vector3d anchorPosition();

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  std::unique_ptr<Planner> planner_;
  std::mutex mutex_;
  std::string frame_id_;
  std::string sampler_;
  int steps_ = 0;
  double eta_ = -1.0;
  int candidates_ = 0;
  ros::ServiceServer service_;
  ros::Publisher plan_pub_;
  ros::Publisher path_pub_;
  ros::Publisher markers_pub_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
};

}  // namespace hmd_planner
