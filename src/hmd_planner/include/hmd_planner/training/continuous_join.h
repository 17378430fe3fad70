#pragma once

#include <vector>

#include "hmd_sim/trajectory_record.h"

namespace hmd_planner {

//! Joins runs of trajectories that continue one another. Maze2D's standard collector drives one
//! agent without resets and cuts its stream at every waypoint arrival (mean 221 steps on Large),
//! so a window longer than one leg (HM-Diffuser's top level spans 406 steps) could only come from
//! the rare long legs; Diffuser's loader cuts the D4RL stream only where it leaves the evaluation
//! goal. A trajectory is appended to the one before it when both have the scene and dims and
//! its first observation lies within `max_gap` (Euclidean, over `position_dims`) of the previous
//! last one: the scene's SceneAdapter::continuationGap() and reachDims(). The joined trajectory
//! keeps the first one's id, goal and other metadata; its rewards are every leg's, step by step.
//! Throws std::invalid_argument for a negative or non-finite gap, no position dims, or a
//! trajectory too narrow for them.
std::vector<hmd_sim::TrajectoryRecord> joinContinuous(
    std::vector<hmd_sim::TrajectoryRecord> records, double max_gap,
    const std::vector<int>& position_dims);

}  // namespace hmd_planner
