#include "hmd_planner/ros/controller_node.h"

#include <hmd_msgs/GetInfo.h>
#include <hmd_msgs/GetPlan.h>

#include <chrono>

#include "hmd_planner/control/closed_loop.h"
#include "hmd_sim/scene_registry.h"

namespace hmd_planner {

ControllerNode::ControllerNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : nh_(nh), pnh_(pnh) {}

bool ControllerNode::init() {
  pnh_.param("free_radius", free_radius_, 0.5);
  pnh_.param("replan_every", replan_every_, 0);
  pnh_.param("replan_lookahead", replan_lookahead_, 26);
  pnh_.param("replan_steps", replan_steps_, 0);
  pnh_.param("use_plan_actions", use_plan_actions_, false);
  pnh_.param("observation_timeout", observation_timeout_, 2.0);
  if (free_radius_ < 0 || replan_every_ < 0 || replan_steps_ < 0 || replan_lookahead_ < 1 ||
      observation_timeout_ <= 0) {
    ROS_FATAL(
        "controller_node: ~free_radius, ~replan_every and ~replan_steps must be >= 0, "
        "~replan_lookahead >= 1, ~observation_timeout > 0");
    return false;
  }
  action_pub_ = nh_.advertise<hmd_msgs::Action>("action", 1);
  observation_sub_ = nh_.subscribe("observation", 1, &ControllerNode::onObservation, this,
                                   ros::TransportHints().tcpNoDelay());
  plan_client_ = nh_.serviceClient<hmd_msgs::GetPlan>("get_plan");
  info_client_ = nh_.serviceClient<hmd_msgs::GetInfo>("get_info");
  server_ = std::make_unique<actionlib::SimpleActionServer<hmd_msgs::GoToGoalAction>>(
      nh_, "go_to_goal", [this](const auto& goal) { execute(goal); }, false);
  server_->start();
  return true;
}

void ControllerNode::onObservation(const hmd_msgs::Observation::ConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = *msg;
  }
  observed_.notify_all();
}

std::optional<hmd_msgs::Observation> ControllerNode::waitForObservation(
    const std::function<bool(const hmd_msgs::Observation&)>& usable) {
  std::unique_lock<std::mutex> lock(mutex_);
  const bool seen = observed_.wait_for(lock, std::chrono::duration<double>(observation_timeout_),
                                       [&] { return (latest_ && usable(*latest_)) || !ros::ok(); });
  if (!seen || !ros::ok()) return std::nullopt;
  return latest_;
}

PlanResult ControllerNode::planOverRos(const PlanRequest& request) {
  hmd_msgs::GetPlan srv;
  srv.request.start.assign(request.start.data(), request.start.data() + request.start.size());
  srv.request.goal.assign(request.goal.data(), request.goal.data() + request.goal.size());
  srv.request.level = request.level;
  srv.request.seed = request.seed;
  srv.request.sampler = request.sampler;
  srv.request.steps = static_cast<uint32_t>(request.steps);
  srv.request.budget_steps = static_cast<uint32_t>(request.budget_steps);
  srv.request.first_segment_only = request.first_segment_only;
  srv.request.objective = request.objective;
  if (!plan_client_.call(srv)) throw std::runtime_error("get_plan is not available");
  if (!srv.response.success) throw std::runtime_error("planner refused: " + srv.response.message);
  const auto& p = srv.response.plan;
  PlanResult result;
  result.dense.resize(p.dense_length, p.state_dim);
  for (uint32_t t = 0; t < p.dense_length; ++t) {
    for (uint32_t d = 0; d < p.state_dim; ++d) {
      result.dense(t, d) = p.dense_states[static_cast<size_t>(t) * p.state_dim + d];
    }
  }
  const uint32_t rows =
      p.action_dim > 0 ? static_cast<uint32_t>(p.actions.size()) / p.action_dim : 0;
  result.actions.resize(rows, p.action_dim);
  for (uint32_t t = 0; t < rows; ++t) {
    for (uint32_t d = 0; d < p.action_dim; ++d) {
      result.actions(t, d) = p.actions[static_cast<size_t>(t) * p.action_dim + d];
    }
  }
  result.start_level = p.levels.empty() ? 1 : static_cast<int>(p.levels.front().level);
  // Route keeping applies to planners that size their plans: HM-Diffuser's.
  result.sized = p.planner == "hmd";
  return result;
}

void ControllerNode::execute(const hmd_msgs::GoToGoalGoalConstPtr& goal) {
  hmd_msgs::GoToGoalResult result;
  auto abort = [&](const std::string& why) {
    result.message = why;
    ROS_WARN_STREAM("go_to_goal aborted: " << why);
    server_->setAborted(result, why);
  };
  if (goal->goal.size() != 2 || !std::isfinite(goal->goal[0]) || !std::isfinite(goal->goal[1])) {
    return abort("goal: expected 2 finite values (x, y)");
  }
  // A goal sent right after a reset can arrive before the observation that reset published (a
  // service and a topic are separate connections), so the latest observation here may be the
  // previous episode's: the episode starts from the one get_info says is current.
  hmd_msgs::GetInfo info;
  if (!info_client_.call(info)) return abort("get_info is not available");
  const uint32_t max_steps = goal->max_steps > 0 ? goal->max_steps : info.response.episode_steps;
  const uint64_t episode = info.response.episode;
  auto observation = waitForObservation([&](const hmd_msgs::Observation& o) {
    return o.episode == episode && o.step >= info.response.step;
  });
  if (!observation) return abort("no observation of the simulator's current episode");
  const Eigen::Vector2d target(goal->goal[0], goal->goal[1]);
  std::shared_ptr<const hmd_sim::SceneAdapter> scene;
  try {
    scene = hmd_sim::makeSceneAdapter(info.response.scene);
  } catch (const std::exception& e) {
    return abort("get_info.scene '" + info.response.scene + "': " + e.what());
  }
  std::unique_ptr<Controller> controller;
  if (use_plan_actions_) {
    controller = std::make_unique<PlannedActionController>(target, free_radius_);
  } else {
    controller = std::make_unique<PdController>(target, free_radius_);
  }
  ClosedLoop loop([this](const PlanRequest& r) { return planOverRos(r); }, scene,
                  ReplanSchedule{replan_every_, replan_steps_, replan_lookahead_},
                  std::move(controller));
  auto state = [](const hmd_msgs::Observation& o) {
    Eigen::VectorXd s(static_cast<Eigen::Index>(o.state.size()));
    for (size_t i = 0; i < o.state.size(); ++i) s[static_cast<Eigen::Index>(i)] = o.state[i];
    return s;
  };
  PlanRequest first;
  first.start = state(*observation);
  first.goal = target;
  first.level = goal->level;
  first.seed = goal->seed;
  try {
    loop.begin(first);
  } catch (const std::exception& e) {
    return abort(e.what());
  }
  hmd_msgs::GoToGoalFeedback feedback;
  bool reached = false;
  uint32_t steps_run = max_steps;
  for (uint32_t step = 0; step < max_steps; ++step) {
    if (server_->isPreemptRequested() || !ros::ok()) {
      result.message = "preempted";
      result.steps = step;
      server_->setPreempted(result, "preempted");
      return;
    }
    Eigen::VectorXd command;
    try {
      command = loop.act(state(*observation));
    } catch (const std::exception& e) {
      return abort(e.what());
    }
    hmd_msgs::Action action;
    action.header.stamp = ros::Time::now();
    action.data.assign(command.data(), command.data() + command.size());
    const uint64_t acted_at = observation->step;
    action_pub_.publish(action);
    observation = waitForObservation(
        [&](const hmd_msgs::Observation& o) { return o.episode != episode || o.step > acted_at; });
    if (!observation) return abort("the simulator stopped answering actions");
    if (observation->episode != episode) {
      return abort("the simulator was reset during the goal (episode " +
                   std::to_string(observation->episode) + ")");
    }
    result.total_reward += observation->reward;
    const double distance = (state(*observation).head<2>() - target).norm();
    reached = reached || scene->goalReached(state(*observation), target);
    feedback.step = step + 1;
    feedback.distance = static_cast<float>(distance);
    feedback.plan_level = loop.currentPlan().start_level;
    feedback.replans = static_cast<uint32_t>(loop.replans());
    server_->publishFeedback(feedback);
    result.final_distance = static_cast<float>(distance);
    // The simulator refuses actions once its episode has ended (its time limit): stop here.
    if (observation->done && step + 1 < max_steps) {
      steps_run = step + 1;
      break;
    }
  }
  result.steps = steps_run;
  result.success = reached;
  result.message = reached ? "reached the goal" : "did not reach the goal";
  if (steps_run < max_steps) {
    result.message += " (the simulator's episode ended at step " +
                      std::to_string(observation->step) + ", before max_steps " +
                      std::to_string(max_steps) + ")";
  }
  server_->setSucceeded(result, result.message);
}

}  // namespace hmd_planner
