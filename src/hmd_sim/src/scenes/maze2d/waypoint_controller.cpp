#include "hmd_sim/scenes/maze2d/waypoint_controller.h"

#include <algorithm>

namespace hmd_sim {

WaypointController::WaypointController(const MazeLayout& layout, Options options)
    : layout_(layout), options_(options) {}

bool WaypointController::setTarget(const Eigen::Vector2d& position, const Eigen::Vector2d& target,
                                   std::mt19937_64& rng) {
  const std::vector<Cell> path =
      layout_.shortestPath(cellAt(position.x(), position.y()), cellAt(target.x(), target.y()));
  if (path.empty()) return false;
  std::uniform_real_distribution<double> jitter(-options_.waypoint_jitter,
                                                options_.waypoint_jitter);
  waypoints_.clear();
  // The first cell is where the agent already is and the last is replaced by the exact target.
  for (size_t i = 1; i + 1 < path.size(); ++i) {
    const double dx = jitter(rng);
    const double dy = jitter(rng);
    waypoints_.push_back(cellCenter(path[i]) + Eigen::Vector2d(dx, dy));
  }
  waypoints_.push_back(target);
  target_ = target;
  next_ = 0;
  return true;
}

Eigen::Vector2d WaypointController::action(const Eigen::Vector4d& observation) {
  const Eigen::Vector2d position = observation.head<2>();
  while (next_ + 1 < waypoints_.size() &&
         (waypoints_[next_] - position).norm() < options_.solve_threshold) {
    ++next_;
  }
  const Eigen::Vector2d& waypoint = waypoints_.empty() ? target_ : waypoints_[next_];
  const Eigen::Vector2d command =
      options_.p_gain * (waypoint - position) + options_.d_gain * observation.tail<2>();
  return command.cwiseMax(-1.0).cwiseMin(1.0);
}

bool WaypointController::done(const Eigen::Vector4d& observation) const {
  return (observation.head<2>() - target_).norm() < options_.solve_threshold;
}

}  // namespace hmd_sim
