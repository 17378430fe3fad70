#pragma once

#include <Eigen/Core>

#include "hmd_planner/control/controller.h"
#include "hmd_planner/planning/trained_models.h"
#include "hmd_sim/env.h"

namespace hmd_planner {

//! The plan's own actions (PlanResult::actions: Diffuser plans them with the states), clipped to
//! the scene's action bounds: Diffuser's locomotion controller. Asking past the plan's last
//! action throws std::out_of_range naming replan_every, since acting on without a plan would
//! be a silent open loop.
class PlanActionController : public Controller {
 public:
  explicit PlanActionController(hmd_sim::Bounds action_bounds);
  void follow(const PlanResult& plan) override;
  Eigen::VectorXd action(const Eigen::VectorXd& observation, int step) override;

 private:
  hmd_sim::Bounds bounds_;
  Eigen::MatrixXd actions_;
};

//! a_t = IDM(observed s_t, planned s_t+1): the inverse-dynamics head closes the loop on the
//! observed state, so the executed path is pulled back onto the plan every step (Decision
//! Diffuser's and the seed's controller). Actions are clipped to the scene's bounds; asking past
//! the plan's last state throws std::out_of_range naming replan_every.
class InverseDynamicsController : public Controller {
 public:
  //! `head` (kind inverse_dynamics) must outlive the controller; std::invalid_argument unless
  //! its dimensions are the bounds' and `obs_dim`.
  InverseDynamicsController(const HeadModel& head, int obs_dim, hmd_sim::Bounds action_bounds);
  void follow(const PlanResult& plan) override;
  Eigen::VectorXd action(const Eigen::VectorXd& observation, int step) override;

 private:
  const HeadModel& head_;
  hmd_sim::Bounds bounds_;
  Eigen::MatrixXd dense_;
};

}  // namespace hmd_planner
