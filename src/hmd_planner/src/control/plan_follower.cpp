#include "hmd_planner/control/plan_follower.h"

#include <algorithm>
#include <limits>

namespace hmd_planner {

PlanFollower::PlanFollower(Eigen::MatrixXd dense, Eigen::Vector2d goal, double free_radius,
                           PlanTracking tracking)
    : dense_(std::move(dense)),
      goal_(std::move(goal)),
      free_radius_(free_radius),
      tracking_(tracking) {}

Eigen::Index PlanFollower::trackedState(const Eigen::Vector4d& s, int step) {
  if (tracking_ == PlanTracking::kClock) return step;
  const Eigen::Index last = dense_.rows() - 1;
  const Eigen::Index end = std::min<Eigen::Index>(last, progress_ + kProgressSearch);
  double nearest = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = progress_; i <= end; ++i) {
    const double distance = (dense_.row(i).head<2>().transpose() - s.head<2>()).squaredNorm();
    if (distance < nearest) {
      nearest = distance;
      progress_ = i;
    }
  }
  return progress_;
}

Eigen::Vector2d PlanFollower::action(const Eigen::Vector4d& s, int step) {
  Eigen::Vector4d waypoint;
  const Eigen::Index last = dense_.rows() - 1;
  if ((s.head<2>() - goal_).norm() <= free_radius_ || last < 0) {
    waypoint << goal_, 0.0, 0.0;
  } else if (const Eigen::Index tracked = trackedState(s, step); tracked < last) {
    waypoint = dense_.row(tracked + 1).transpose().head<4>();
  } else {
    waypoint << dense_.row(last).head<2>().transpose(), 0.0, 0.0;
  }
  return (waypoint.head<2>() - s.head<2>()) + (waypoint.tail<2>() - s.tail<2>());
}

}  // namespace hmd_planner
