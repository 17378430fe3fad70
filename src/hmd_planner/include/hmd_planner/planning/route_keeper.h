#pragma once

#include <Eigen/Core>

#include "hmd_planner/planning/planner.h"
#include "hmd_sim/scene_adapter.h"

namespace hmd_planner {

//! Closed-loop replanning for a planner that sizes its plans (HM-Diffuser). Replanning every
//! decision from scratch to the goal lets each fresh sample span a full top window again and
//! pick its own route, so the agent dithers and never arrives. Instead the first plan's dense
//! route and schedule are kept: a decision at step t plans from the current state to the first
//! plan's state due `lookahead` steps later, with `lookahead` as the budget (one dense window,
//! the pattern the model trains most); near the end, to the goal itself with the steps until it
//! is due, at least `lookahead`. Route states the agent would not fit at are skipped.
class RouteKeeper {
 public:
  struct Target {
    Eigen::VectorXd goal;  //!< full observation of the route state (or the goal position)
    int budget_steps = 0;
  };

  //! `first_plan` must hold a dense plan of at least two states; `goal` is the episode's (x, y).
  RouteKeeper(const PlanResult& first_plan, Eigen::Vector2d goal, int lookahead);

  //! Route states the scene says the agent does not fit at (SceneAdapter::stateFits) are skipped.
  Target targetAt(int t, const hmd_sim::SceneAdapter& scene) const;

 private:
  Eigen::MatrixXd route_;  //!< the first plan's dense states, one per step
  Eigen::Vector2d goal_;
  int lookahead_ = 1;
};

}  // namespace hmd_planner
