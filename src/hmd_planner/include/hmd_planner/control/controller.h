#pragma once

#include <Eigen/Core>

#include "hmd_planner/control/plan_follower.h"
#include "hmd_planner/planning/planner.h"

namespace hmd_planner {

//! Turns the plan being followed and the observed state into an action. One interface for every
//! closed loop (hmd_eval in process, controller_node over ROS): the PD follower for goal scenes;
//! the inverse-dynamics controller for locomotion joins it with the locomotion planning issue.
class Controller {
 public:
  virtual ~Controller() = default;
  //! Starts following a fresh plan (its first dense state is where it was planned from).
  virtual void follow(const PlanResult& plan) = 0;
  //! The action for `observation`, `step` control steps after the current plan started; a
  //! controller may track where the agent is along the plan (PlanTracking::kProgress).
  virtual Eigen::VectorXd action(const Eigen::VectorXd& observation, int step) = 0;
};

//! Diffuser's PD rule on the dense plan (PlanFollower), free to aim at the goal itself only
//! within `free_radius` of it (the paper's restriction).
class PdController : public Controller {
 public:
  PdController(Eigen::Vector2d goal, double free_radius,
               PlanTracking tracking = PlanTracking::kClock);
  void follow(const PlanResult& plan) override;
  Eigen::VectorXd action(const Eigen::VectorXd& observation, int step) override;

 protected:
  Eigen::Vector2d goal_;
  double free_radius_;
  PlanTracking tracking_;
  PlanFollower follower_;
};

//! The planner's own inferred actions (PlanResult::actions) while they last and the agent is
//! outside the goal's free radius; the PD rule otherwise.
class PlannedActionController : public PdController {
 public:
  using PdController::PdController;
  void follow(const PlanResult& plan) override;
  Eigen::VectorXd action(const Eigen::VectorXd& observation, int step) override;

 private:
  Eigen::MatrixXd actions_;
};

}  // namespace hmd_planner
