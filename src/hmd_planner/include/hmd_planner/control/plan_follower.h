#pragma once

#include <Eigen/Core>

namespace hmd_planner {

//! Diffuser's PD rule on a dense plan: waypoint = plan[t + 1] (the last state, at rest, once the
//! plan is used up), a = Kp (wp_xy - xy) + Kd (wp_v - v) with Kp = Kd = 1, clipped by the sim.
//! The paper's restriction: only within `free_radius` of the goal may the rule aim at the goal
//! itself instead of the plan, so the plan, not the controller, decides the route.
class PlanFollower {
 public:
  PlanFollower() = default;
  PlanFollower(Eigen::MatrixXd dense, Eigen::Vector2d goal, double free_radius);

  //! Action for the observation at `step` steps after the plan started.
  Eigen::Vector2d action(const Eigen::Vector4d& observation, int step) const;
  const Eigen::MatrixXd& dense() const { return dense_; }

 private:
  Eigen::MatrixXd dense_;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  double free_radius_ = 0.5;
};

}  // namespace hmd_planner
