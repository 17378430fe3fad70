#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>

#include "hmd_planner/control/controller.h"
#include "hmd_planner/planning/planner.h"
#include "hmd_planner/planning/route_keeper.h"
#include "hmd_sim/scene_adapter.h"

namespace hmd_planner {

//! When and how a closed loop replans.
struct ReplanSchedule {
  int replan_every = 0;       //!< steps between decisions; 0: follow the first plan throughout
  int replan_steps = 0;       //!< DDIM steps of a replan; 0: the first request's sampler and steps
  int replan_lookahead = 26;  //!< route keeping: how far ahead on the first route to aim
  //! > 0: warm-start every replan from the plan being followed (PlanRequest::warm_start), this
  //! share of the schedule run again; 0: every replan from noise.
  double warm_start_noise = 0.0;
};

//! The one closed loop of the suite, shared by hmd_eval (in process) and controller_node (over
//! ROS): plans once, then acts through a Controller, replanning on the schedule. A replan at step
//! t plans from the observed state with seed first.seed * 1000003 + t, refining only the first
//! window of each level; when the first plan comes from a planner that sizes its plans
//! (PlanResult::sized: HM-Diffuser) it aims at the first route's state `replan_lookahead` steps
//! ahead (RouteKeeper) instead of the goal.
class ClosedLoop {
 public:
  //! Plans a request (the planner in process, or the get_plan service); throws on a failure.
  using PlanFunction = std::function<PlanResult(const PlanRequest&)>;

  ClosedLoop(PlanFunction plan, std::shared_ptr<const hmd_sim::SceneAdapter> scene,
             ReplanSchedule schedule, std::unique_ptr<Controller> controller);

  //! Plans the episode's first plan and starts following it at step 0.
  const PlanResult& begin(const PlanRequest& first);
  //! The action for the observation at the current step (replanning first when due); then the
  //! loop advances one step.
  Eigen::VectorXd act(const Eigen::VectorXd& observation);

  int step() const { return step_; }
  //! Steps taken since the current plan began: after act(), the index in currentPlan().dense of
  //! the state planned for the next observation.
  int stepsIntoPlan() const { return since_plan_; }
  int replans() const { return replans_; }
  double replanSeconds() const { return replan_seconds_; }  //!< summed over every replan
  const PlanResult& firstPlan() const { return first_plan_; }
  const PlanResult& currentPlan() const { return current_plan_; }

 private:
  PlanFunction plan_;
  std::shared_ptr<const hmd_sim::SceneAdapter> scene_;
  ReplanSchedule schedule_;
  std::unique_ptr<Controller> controller_;
  PlanRequest first_request_;
  PlanResult first_plan_;
  PlanResult current_plan_;
  std::optional<RouteKeeper> route_;
  int step_ = 0;
  int since_plan_ = 0;
  int replans_ = 0;
  double replan_seconds_ = 0.0;
};

}  // namespace hmd_planner
