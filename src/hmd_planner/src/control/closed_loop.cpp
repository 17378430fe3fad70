#include "hmd_planner/control/closed_loop.h"

#include <stdexcept>
#include <string>

namespace hmd_planner {

ClosedLoop::ClosedLoop(PlanFunction plan, std::shared_ptr<const hmd_sim::SceneAdapter> scene,
                       ReplanSchedule schedule, std::unique_ptr<Controller> controller)
    : plan_(std::move(plan)),
      scene_(std::move(scene)),
      schedule_(schedule),
      controller_(std::move(controller)) {
  if (schedule_.replan_every < 0 || schedule_.replan_steps < 0 || schedule_.replan_lookahead < 1) {
    throw std::invalid_argument(
        "replan_every and replan_steps must be >= 0 and replan_lookahead >= 1");
  }
  if (!(schedule_.warm_start_noise >= 0.0 && schedule_.warm_start_noise <= 1.0)) {
    throw std::invalid_argument("warm_start_noise: expected 0 (off) to 1, got " +
                                std::to_string(schedule_.warm_start_noise));
  }
}

const PlanResult& ClosedLoop::begin(const PlanRequest& first) {
  first_request_ = first;
  first_plan_ = plan_(first);
  current_plan_ = first_plan_;
  route_.reset();
  if (schedule_.replan_every > 0 && first_plan_.sized && first_plan_.dense.rows() >= 2 &&
      first.goal.size() >= 2) {
    route_.emplace(first_plan_, first.goal.head<2>(), schedule_.replan_lookahead);
  }
  controller_->follow(first_plan_);
  step_ = 0;
  since_plan_ = 0;
  replans_ = 0;
  replan_seconds_ = 0.0;
  return first_plan_;
}

Eigen::VectorXd ClosedLoop::act(const Eigen::VectorXd& observation) {
  if (schedule_.replan_every > 0 && step_ > 0 && step_ % schedule_.replan_every == 0) {
    PlanRequest replan = first_request_;
    replan.start = observation;
    replan.seed = first_request_.seed * 1000003ULL + static_cast<uint64_t>(step_);
    replan.steps = schedule_.replan_steps > 0 ? schedule_.replan_steps : first_request_.steps;
    replan.sampler = schedule_.replan_steps > 0 ? "ddim" : first_request_.sampler;
    replan.first_segment_only = true;
    if (schedule_.warm_start_noise > 0.0) {
      replan.warm_start = {current_plan_.levels, current_plan_.actions, since_plan_,
                           schedule_.warm_start_noise};
    }
    if (route_) {
      const RouteKeeper::Target target = route_->targetAt(step_, *scene_);
      replan.goal = target.goal;
      replan.budget_steps = target.budget_steps;
    }
    current_plan_ = plan_(replan);
    controller_->follow(current_plan_);
    since_plan_ = 0;
    ++replans_;
    replan_seconds_ += current_plan_.seconds;
  }
  Eigen::VectorXd action = controller_->action(observation, since_plan_);
  ++since_plan_;
  ++step_;
  return action;
}

}  // namespace hmd_planner
