#pragma once

#include <Eigen/Core>

namespace hmd_planner {

//! Which plan state the follower aims at.
enum class PlanTracking {
  //! plan[t + 1], t steps after the plan started: Diffuser's rule, the tables' protocol. An agent
  //! that falls behind (at corners) aims further and further ahead, across the walls between.
  kClock,
  //! The state after the plan state nearest the agent, searched forward from the last one found:
  //! the agent follows the route at its own pace, so falling behind costs time but not the route.
  //! On Giant it loses more time than the clock rule loses to walls (docs/reproduce.md, "Giant's
  //! HM-Diffuser-X"), so it is hmd_eval's experiment, not the protocol.
  kProgress,
};

//! Diffuser's PD rule on a dense plan: a = Kp (wp_xy - xy) + Kd (wp_v - v) with Kp = Kd = 1,
//! clipped by the sim, where the waypoint wp is the plan state `tracking` picks (the last state,
//! at rest, once the plan is used up). The paper's restriction: only within `free_radius` of the
//! goal may the rule aim at the goal itself instead of the plan, so the plan, not the controller,
//! decides the route.
class PlanFollower {
 public:
  //! How far ahead of the last nearest state kProgress looks for the next one: far enough for an
  //! agent faster than its plan, short enough that a route passing the same place twice is not
  //! skipped.
  static constexpr int kProgressSearch = 20;

  PlanFollower() = default;
  PlanFollower(Eigen::MatrixXd dense, Eigen::Vector2d goal, double free_radius,
               PlanTracking tracking = PlanTracking::kClock);

  //! Action for the observation at `step` steps after the plan started; kProgress advances the
  //! agent's position along the plan.
  Eigen::Vector2d action(const Eigen::Vector4d& observation, int step);
  const Eigen::MatrixXd& dense() const { return dense_; }

 private:
  // The plan state whose successor is the waypoint.
  Eigen::Index trackedState(const Eigen::Vector4d& observation, int step);

  Eigen::MatrixXd dense_;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  double free_radius_ = 0.5;
  PlanTracking tracking_ = PlanTracking::kClock;
  Eigen::Index progress_ = 0;
};

}  // namespace hmd_planner
