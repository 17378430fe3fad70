#pragma once

#include <actionlib/server/simple_action_server.h>
#include <hmd_msgs/Action.h>
#include <hmd_msgs/GetPlan.h>
#include <hmd_msgs/GoToGoalAction.h>
#include <hmd_msgs/Observation.h>
#include <hmd_msgs/RunEpisodeAction.h>
#include <ros/ros.h>

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "hmd_planner/planning/planner.h"

namespace hmd_planner {

//! Drives the simulator along plans from planner_node: the `go_to_goal` action for goal scenes
//! (Maze2D) and the `run_episode` action for return scenes (Hopper, Walker2d).
//!
//! Private parameters: ~free_radius (0.5, the paper's near-goal freedom of the PD rule),
//! ~replan_every (go_to_goal: 0 plans once, as Diffuser's protocol; run_episode: 0 means every
//! step, Diffuser's locomotion protocol; N: a new plan from the current state every N steps, in
//! replanning mode, with ~replan_steps denoising steps, 0 = the model's; an HM-Diffuser plan to a
//! goal keeps the first plan's route and aims at its state ~replan_lookahead (26) steps ahead
//! with that budget, as RouteKeeper does in hmd_eval), ~use_plan_actions (go_to_goal; false:
//! Diffuser's PD rule on the dense states; true: the plan's inverse-dynamics actions),
//! ~inverse_dynamics (a model directory of kind inverse_dynamics for run_episode's idm
//! controller; empty: none), ~observation_timeout (2.0 s of wall time). Subscribes
//! `observation`, publishes `action`, calls `get_plan`, `get_info` and (run_episode) `reset`.
//! Feedback: go_to_goal: step, distance to the goal, the level the current plan started from,
//! replans; run_episode: step, return so far, the last decision's time, replans. A new goal
//! preempts the running one of the same action; one episode runs at a time, a goal of the other
//! action meanwhile is aborted saying so.
class ControllerNode {
 public:
  ControllerNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  bool init();

 private:
  void onObservation(const hmd_msgs::Observation::ConstPtr& msg);
  void execute(const hmd_msgs::GoToGoalGoalConstPtr& goal);
  void runEpisode(const hmd_msgs::RunEpisodeGoalConstPtr& goal);
  //! Waits (wall time) until the latest observation is `usable`; empty on timeout.
  std::optional<hmd_msgs::Observation> waitForObservation(
      const std::function<bool(const hmd_msgs::Observation&)>& usable);
  //! Publishes `command` for the state in `current` and waits for the observation it produced.
  //! Empty, with `why` saying so, when the simulator stops answering or starts another episode
  //! (`run` names what was running: "goal", "episode").
  std::optional<hmd_msgs::Observation> actAndObserve(const Eigen::VectorXd& command,
                                                     const hmd_msgs::Observation& current,
                                                     const std::string& run, std::string& why);
  //! Plans through the get_plan service (the closed loop's PlanFunction); throws
  //! std::runtime_error saying why when the service is missing or refuses.
  PlanResult planOverRos(const PlanRequest& request);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  double free_radius_ = 0.5;
  int replan_every_ = 0;
  int replan_lookahead_ = 26;
  int replan_steps_ = 0;
  double warm_start_noise_ = 0.0;  //!< ~warm_start_noise: ReplanSchedule::warm_start_noise
  bool use_plan_actions_ = false;
  double observation_timeout_ = 2.0;
  std::optional<HeadModel> inverse_dynamics_;

  ros::Subscriber observation_sub_;
  ros::Publisher action_pub_;
  ros::ServiceClient plan_client_;
  ros::ServiceClient info_client_;
  ros::ServiceClient reset_client_;
  std::unique_ptr<actionlib::SimpleActionServer<hmd_msgs::GoToGoalAction>> server_;
  std::unique_ptr<actionlib::SimpleActionServer<hmd_msgs::RunEpisodeAction>> episode_server_;
  //! Set while either action drives the simulator: two loops must not act on it at once.
  std::atomic<bool> driving_{false};

  std::mutex mutex_;
  std::condition_variable observed_;
  std::optional<hmd_msgs::Observation> latest_;
};

}  // namespace hmd_planner
