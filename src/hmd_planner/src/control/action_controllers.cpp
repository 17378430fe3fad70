#include "hmd_planner/control/action_controllers.h"

#include <stdexcept>
#include <string>

namespace hmd_planner {
namespace {

Eigen::VectorXd clipToBounds(const Eigen::VectorXd& action, const hmd_sim::Bounds& bounds) {
  return action.cwiseMax(bounds.low).cwiseMin(bounds.high);
}

std::out_of_range pastThePlan(int step, Eigen::Index available, const char* what) {
  return std::out_of_range("replan_every: the plan holds " + std::to_string(available) + " " +
                           what + ", the loop asked for step " + std::to_string(step) +
                           "; replan at most every " + std::to_string(available) + " steps");
}

}  // namespace

PlanActionController::PlanActionController(hmd_sim::Bounds action_bounds)
    : bounds_(std::move(action_bounds)) {}

void PlanActionController::follow(const PlanResult& plan) {
  if (plan.actions.cols() != bounds_.low.size()) {
    throw std::invalid_argument(
        "controller 'actions': the plan carries " + std::to_string(plan.actions.cols()) +
        " action dimensions, the scene acts in " + std::to_string(bounds_.low.size()));
  }
  actions_ = plan.actions;
}

Eigen::VectorXd PlanActionController::action(const Eigen::VectorXd& /*observation*/, int step) {
  if (step < 0 || step >= actions_.rows()) throw pastThePlan(step, actions_.rows(), "actions");
  return clipToBounds(actions_.row(step).transpose(), bounds_);
}

InverseDynamicsController::InverseDynamicsController(const HeadModel& head, int obs_dim,
                                                     hmd_sim::Bounds action_bounds)
    : head_(head), bounds_(std::move(action_bounds)) {
  if (head_.header.obs_dim != obs_dim || head_.header.action_dim != bounds_.low.size()) {
    throw std::invalid_argument("controller 'idm': the inverse-dynamics head " + head_.header.dir +
                                " maps " + std::to_string(head_.header.obs_dim) +
                                "-dim states to " + std::to_string(head_.header.action_dim) +
                                "-dim actions, the scene has " + std::to_string(obs_dim) + " and " +
                                std::to_string(bounds_.low.size()));
  }
}

void InverseDynamicsController::follow(const PlanResult& plan) {
  if (plan.dense.cols() != head_.header.obs_dim) {
    throw std::invalid_argument("controller 'idm': the plan has " +
                                std::to_string(plan.dense.cols()) + "-dim states, the head " +
                                std::to_string(head_.header.obs_dim));
  }
  dense_ = plan.dense;
}

Eigen::VectorXd InverseDynamicsController::action(const Eigen::VectorXd& observation, int step) {
  if (step < 0 || step + 1 >= dense_.rows()) throw pastThePlan(step, dense_.rows() - 1, "steps");
  const Eigen::MatrixXd from = observation.transpose();
  const Eigen::MatrixXd to = dense_.row(step + 1);
  return clipToBounds(inferActions(head_, from, to).row(0).transpose(), bounds_);
}

}  // namespace hmd_planner
