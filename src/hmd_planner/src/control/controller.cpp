#include "hmd_planner/control/controller.h"

namespace hmd_planner {

PdController::PdController(Eigen::Vector2d goal, double free_radius, PlanTracking tracking)
    : goal_(std::move(goal)), free_radius_(free_radius), tracking_(tracking) {}

void PdController::follow(const PlanResult& plan) {
  follower_ = PlanFollower(plan.dense, goal_, free_radius_, tracking_);
}

Eigen::VectorXd PdController::action(const Eigen::VectorXd& observation, int step) {
  return follower_.action(observation.head<4>(), step);
}

void PlannedActionController::follow(const PlanResult& plan) {
  PdController::follow(plan);
  actions_ = plan.actions;
}

Eigen::VectorXd PlannedActionController::action(const Eigen::VectorXd& observation, int step) {
  if (step < actions_.rows() && (observation.head<2>() - goal_).norm() > free_radius_) {
    return actions_.row(step).transpose();
  }
  return PdController::action(observation, step);
}

}  // namespace hmd_planner
