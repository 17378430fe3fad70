#include "hmd_planner/control/plan_follower.h"

namespace hmd_planner {

PlanFollower::PlanFollower(Eigen::MatrixXd dense, Eigen::Vector2d goal, double free_radius)
    : dense_(std::move(dense)), goal_(std::move(goal)), free_radius_(free_radius) {}

Eigen::Vector2d PlanFollower::action(const Eigen::Vector4d& s, int step) const {
  Eigen::Vector4d waypoint;
  const Eigen::Index last = dense_.rows() - 1;
  if ((s.head<2>() - goal_).norm() <= free_radius_ || last < 0) {
    waypoint << goal_, 0.0, 0.0;
  } else if (step < last) {
    waypoint = dense_.row(step + 1).transpose().head<4>();
  } else {
    waypoint << dense_.row(last).head<2>().transpose(), 0.0, 0.0;
  }
  return (waypoint.head<2>() - s.head<2>()) + (waypoint.tail<2>() - s.tail<2>());
}

}  // namespace hmd_planner
