#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

#include "hmd_sim/scenes/maze2d/maze_layout.h"

namespace hmd_sim {

//! D4RL's expert for Maze2D: a shortest path over the grid, then a PD rule towards each waypoint.
//! D4RL finds the path by Q-iteration on the grid; breadth-first search gives the same shortest
//! paths (ties may break differently).
class WaypointController {
 public:
  struct Options {
    double p_gain = 10.0;
    double d_gain = -1.0;
    double solve_threshold = 0.1;  //!< distance at which a waypoint or the target counts as reached
    //! Intermediate waypoints are cell centres + U(-jitter, jitter) per axis. D4RL subtracts
    //! U(0, 0.2) to undo its 0.2 wall offset; our walls sit on the cell grid, so it is symmetric.
    double waypoint_jitter = 0.1;
  };

  explicit WaypointController(const MazeLayout& layout) : WaypointController(layout, Options{}) {}
  WaypointController(const MazeLayout& layout, Options options);

  //! Plans from the agent's position to `target`. Returns false if no path exists.
  bool setTarget(const Eigen::Vector2d& position, const Eigen::Vector2d& target,
                 std::mt19937_64& rng);
  //! PD action towards the current waypoint, clipped to [-1, 1]; advances reached waypoints.
  Eigen::Vector2d action(const Eigen::Vector4d& observation);
  //! The target is within solve_threshold.
  bool done(const Eigen::Vector4d& observation) const;

  const Eigen::Vector2d& target() const { return target_; }
  const std::vector<Eigen::Vector2d>& waypoints() const { return waypoints_; }

 private:
  const MazeLayout& layout_;
  Options options_;
  Eigen::Vector2d target_ = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> waypoints_;
  size_t next_ = 0;
};

}  // namespace hmd_sim
