#include "hmd_planner/ros/controller_node.h"

#include <hmd_msgs/GetInfo.h>
#include <hmd_msgs/GetPlan.h>
#include <hmd_msgs/Reset.h>

#include <chrono>

#include "hmd_planner/control/action_controllers.h"
#include "hmd_planner/control/closed_loop.h"
#include "hmd_planner/ros/plan_messages.h"
#include "hmd_sim/ros/topic_links.h"
#include "hmd_sim/scene_registry.h"

namespace hmd_planner {
namespace {

// Claims the simulator for one action's episode; released when it goes out of scope.
class DrivingClaim {
 public:
  explicit DrivingClaim(std::atomic<bool>& driving) : driving_(driving) {
    held_ = !driving_.exchange(true);
  }
  ~DrivingClaim() {
    if (held_) driving_ = false;
  }
  DrivingClaim(const DrivingClaim&) = delete;
  DrivingClaim& operator=(const DrivingClaim&) = delete;
  bool held() const { return held_; }

 private:
  std::atomic<bool>& driving_;
  bool held_ = false;
};

Eigen::VectorXd stateOf(const hmd_msgs::Observation& o) {
  Eigen::VectorXd s(static_cast<Eigen::Index>(o.state.size()));
  for (size_t i = 0; i < o.state.size(); ++i) s[static_cast<Eigen::Index>(i)] = o.state[i];
  return s;
}

}  // namespace

ControllerNode::ControllerNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : nh_(nh), pnh_(pnh) {}

bool ControllerNode::init() {
  pnh_.param("free_radius", free_radius_, 0.5);
  pnh_.param("replan_every", replan_every_, 0);
  pnh_.param("replan_lookahead", replan_lookahead_, 26);
  pnh_.param("replan_steps", replan_steps_, 0);
  pnh_.param("warm_start_noise", warm_start_noise_, 0.0);
  pnh_.param("use_plan_actions", use_plan_actions_, false);
  pnh_.param("observation_timeout", observation_timeout_, 2.0);
  std::string inverse_dynamics;
  pnh_.param<std::string>("inverse_dynamics", inverse_dynamics, "");
  if (free_radius_ < 0 || replan_every_ < 0 || replan_steps_ < 0 || replan_lookahead_ < 1 ||
      observation_timeout_ <= 0 || !(warm_start_noise_ >= 0.0 && warm_start_noise_ <= 1.0)) {
    ROS_FATAL(
        "controller_node: ~free_radius, ~replan_every and ~replan_steps must be >= 0, "
        "~replan_lookahead >= 1, ~observation_timeout > 0, ~warm_start_noise in [0, 1]");
    return false;
  }
  if (!inverse_dynamics.empty()) {
    try {
      inverse_dynamics_ = loadHeadModel(inverse_dynamics, "inverse_dynamics");
    } catch (const std::exception& e) {
      ROS_FATAL_STREAM("controller_node: ~inverse_dynamics: " << e.what());
      return false;
    }
  }
  action_pub_ = nh_.advertise<hmd_msgs::Action>("action", 1);
  observation_sub_ = nh_.subscribe("observation", 1, &ControllerNode::onObservation, this,
                                   ros::TransportHints().tcpNoDelay());
  plan_client_ = nh_.serviceClient<hmd_msgs::GetPlan>("get_plan");
  info_client_ = nh_.serviceClient<hmd_msgs::GetInfo>("get_info");
  reset_client_ = nh_.serviceClient<hmd_msgs::Reset>("reset");
  server_ = std::make_unique<actionlib::SimpleActionServer<hmd_msgs::GoToGoalAction>>(
      nh_, "go_to_goal", [this](const auto& goal) { execute(goal); }, false);
  episode_server_ = std::make_unique<actionlib::SimpleActionServer<hmd_msgs::RunEpisodeAction>>(
      nh_, "run_episode", [this](const auto& goal) { runEpisode(goal); }, false);
  server_->start();
  episode_server_->start();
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

std::optional<hmd_msgs::Observation> ControllerNode::actAndObserve(
    const Eigen::VectorXd& command, const hmd_msgs::Observation& current, const std::string& run,
    std::string& why) {
  // A goal sent right after launch would otherwise lose its first action to a link not yet up and
  // wait for an answer that never comes; the bound is the observation's.
  if (!hmd_sim::waitForTopicLinks([this] { return action_pub_.getNumSubscribers() > 0; },
                                  observation_timeout_)) {
    why = "no simulator subscribes to 'action' (is hmd_sim's sim_node running?)";
    return std::nullopt;
  }
  hmd_msgs::Action action;
  action.header.stamp = ros::Time::now();
  action.data.assign(command.data(), command.data() + command.size());
  action_pub_.publish(action);
  std::optional<hmd_msgs::Observation> next =
      waitForObservation([&](const hmd_msgs::Observation& o) {
        return o.episode != current.episode || o.step > current.step;
      });
  if (!next) {
    why = "the simulator stopped answering actions";
    return std::nullopt;
  }
  if (next->episode != current.episode) {
    why = "the simulator was reset during the " + run + " (episode " +
          std::to_string(next->episode) + ")";
    return std::nullopt;
  }
  return next;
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
  if (request.warm_start.active()) {
    srv.request.warm_start_noise = static_cast<float>(request.warm_start.noise);
    srv.request.warm_start_plan = warmStartMessage(request.warm_start);
    srv.request.warm_start_steps_executed =
        static_cast<uint32_t>(request.warm_start.steps_executed);
  }
  if (!plan_client_.call(srv)) throw std::runtime_error("get_plan is not available");
  if (!srv.response.success) throw std::runtime_error("planner refused: " + srv.response.message);
  return fromPlanMessage(srv.response.plan, "get_plan's plan");
}

void ControllerNode::execute(const hmd_msgs::GoToGoalGoalConstPtr& goal) {
  hmd_msgs::GoToGoalResult result;
  auto abort = [&](const std::string& why) {
    result.message = why;
    ROS_WARN_STREAM("go_to_goal aborted: " << why);
    server_->setAborted(result, why);
  };
  const DrivingClaim claim(driving_);
  if (!claim.held()) return abort("a run_episode goal is driving the simulator; cancel it first");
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
  ClosedLoop loop(
      [this](const PlanRequest& r) { return planOverRos(r); }, scene,
      ReplanSchedule{replan_every_, replan_steps_, replan_lookahead_, warm_start_noise_},
      std::move(controller));
  PlanRequest first;
  first.start = stateOf(*observation);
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
      command = loop.act(stateOf(*observation));
    } catch (const std::exception& e) {
      return abort(e.what());
    }
    std::string why;
    observation = actAndObserve(command, *observation, "goal", why);
    if (!observation) return abort(why);
    result.total_reward += observation->reward;
    const double distance = (stateOf(*observation).head<2>() - target).norm();
    reached = reached || scene->goalReached(stateOf(*observation), target);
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

void ControllerNode::runEpisode(const hmd_msgs::RunEpisodeGoalConstPtr& goal) {
  hmd_msgs::RunEpisodeResult result;
  auto abort = [&](const std::string& why) {
    result.message = why;
    ROS_WARN_STREAM("run_episode aborted: " << why);
    episode_server_->setAborted(result, why);
  };
  const DrivingClaim claim(driving_);
  if (!claim.held()) return abort("a go_to_goal goal is driving the simulator; cancel it first");
  const std::string kind = goal->controller.empty() ? "actions" : goal->controller;
  if (kind != "actions" && kind != "idm") {
    return abort("controller: '" + goal->controller + "', expected actions, idm or empty");
  }
  if (kind == "idm" && !inverse_dynamics_) {
    return abort(
        "controller: idm needs the controller_node's ~inverse_dynamics parameter (a model "
        "directory of kind inverse_dynamics)");
  }
  hmd_msgs::GetInfo info;
  if (!info_client_.call(info)) return abort("get_info is not available");
  std::shared_ptr<const hmd_sim::SceneAdapter> scene;
  try {
    scene = hmd_sim::makeSceneAdapter(info.response.scene);
  } catch (const std::exception& e) {
    return abort("get_info.scene '" + info.response.scene + "': " + e.what());
  }
  if (scene->hasGoal()) {
    return abort("scene '" + info.response.scene + "' has goals: send go_to_goal instead");
  }
  const hmd_sim::Bounds action_bounds = scene->makeEnv()->actionBounds();
  std::unique_ptr<Controller> controller;
  try {
    if (kind == "idm") {
      controller = std::make_unique<InverseDynamicsController>(
          *inverse_dynamics_, static_cast<int>(info.response.obs_dim), action_bounds);
    } else {
      controller = std::make_unique<PlanActionController>(action_bounds);
    }
  } catch (const std::exception& e) {
    return abort(e.what());
  }
  hmd_msgs::Reset reset;
  reset.request.seed = goal->seed;
  if (!reset_client_.call(reset)) return abort("reset is not available");
  if (!reset.response.success) return abort("reset refused: " + reset.response.message);
  std::optional<hmd_msgs::Observation> observation = reset.response.observation;
  ClosedLoop loop([this](const PlanRequest& r) { return planOverRos(r); }, scene,
                  ReplanSchedule{replan_every_ > 0 ? replan_every_ : 1, replan_steps_,
                                 replan_lookahead_, warm_start_noise_},
                  std::move(controller));
  PlanRequest first;
  first.start = stateOf(*observation);
  first.objective = "return";
  first.seed = goal->seed;
  using Clock = std::chrono::steady_clock;
  double decision_seconds_sum = 0.0;
  int decisions = 0;
  try {
    const Clock::time_point planned_from = Clock::now();
    loop.begin(first);
    decision_seconds_sum += std::chrono::duration<double>(Clock::now() - planned_from).count();
    ++decisions;
  } catch (const std::exception& e) {
    return abort(e.what());
  }
  const uint32_t max_steps = goal->max_steps > 0 ? goal->max_steps : info.response.episode_steps;
  hmd_msgs::RunEpisodeFeedback feedback;
  std::string ending = "reached max_steps " + std::to_string(max_steps);
  uint32_t step = 0;
  while (step < max_steps) {
    if (episode_server_->isPreemptRequested() || !ros::ok()) {
      result.message = "preempted";
      result.steps = step;
      episode_server_->setPreempted(result, "preempted");
      return;
    }
    const int replans_before = loop.replans();
    const Clock::time_point asked = Clock::now();
    Eigen::VectorXd command;
    try {
      command = loop.act(stateOf(*observation));
    } catch (const std::exception& e) {
      return abort(e.what());
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - asked).count();
    if (loop.replans() > replans_before) {
      decision_seconds_sum += seconds;
      ++decisions;
      feedback.decision_seconds = static_cast<float>(seconds);
    }
    std::string why;
    observation = actAndObserve(command, *observation, "episode", why);
    if (!observation) return abort(why);
    ++step;
    result.total_reward += observation->reward;
    feedback.step = step;
    feedback.return_so_far = result.total_reward;
    feedback.replans = static_cast<uint32_t>(loop.replans());
    episode_server_->publishFeedback(feedback);
    if (observation->done) {
      result.terminated = observation->terminated;
      ending = observation->terminated ? "the scene terminated it at step " + std::to_string(step)
                                       : "its time limit at step " + std::to_string(step);
      break;
    }
  }
  result.steps = step;
  result.info_keys = observation->info_keys;
  result.info_values = observation->info_values;
  result.normalized_score =
      static_cast<float>(scene->referenceScores().normalize(result.total_reward));
  result.mean_decision_seconds = static_cast<float>(decision_seconds_sum / decisions);
  result.success = true;
  char summary[200];
  std::snprintf(summary, sizeof(summary), "return %.1f, normalized score: %.1f; ended by ",
                result.total_reward, result.normalized_score);
  result.message = summary + ending;
  ROS_INFO_STREAM("run_episode seed " << goal->seed << ": " << result.message);
  episode_server_->setSucceeded(result, result.message);
}

}  // namespace hmd_planner
