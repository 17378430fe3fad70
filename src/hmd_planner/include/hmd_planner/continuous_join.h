#pragma once

#include <vector>

#include "hmd_sim/trajectory_record.h"

namespace hmd_planner {

//! Joins runs of trajectories that continue one another. The standard collector drives one agent
//! without resets and cuts its stream at every waypoint arrival (mean 221 steps on Large), so a
//! window longer than one leg (HM-Diffuser's top level spans 406 steps) could only come from the
//! rare long legs; Diffuser's loader cuts the D4RL stream only where it leaves the evaluation
//! goal. A trajectory is appended to the one before it when both have the scene and dims and
//! its first position lies within `max_position_gap` of the previous last one (one physics
//! step's reach: the collector records the state after the previous leg's last action there).
//! Positions are the first two observation columns (Maze2D's x, y). The joined trajectory keeps
//! the first one's id, goal and other metadata; its rewards are every leg's, step by step.
std::vector<hmd_sim::TrajectoryRecord> joinContinuous(
    std::vector<hmd_sim::TrajectoryRecord> records, double max_position_gap);

//! The gap up to which a Maze2D leg continues the one before: one physics step's largest
//! displacement (kMaxSpeed * dt along each axis) with half a step of slack, since contacts may
//! nudge the state after the last action.
double maze2dContinuationGap();

}  // namespace hmd_planner
