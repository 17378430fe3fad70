#include "hmd_planner/controller_node.h"

#include <hmd_msgs/GetInfo.h>
#include <hmd_msgs/GetPlan.h>

#include <chrono>

#include "hmd_planner/route_keeper.h"
#include "hmd_sim/scene_spec.h"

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

bool ControllerNode::plan(hmd_msgs::GetPlan::Request request, const Eigen::Vector2d& episode_goal,
                          PlanFollower* out, hmd_msgs::Plan* plan, std::string* error) {
  hmd_msgs::GetPlan srv;
  srv.request = std::move(request);
  if (!plan_client_.call(srv)) {
    *error = "get_plan is not available";
    return false;
  }
  if (!srv.response.success) {
    *error = "planner refused: " + srv.response.message;
    return false;
  }
  const auto& p = srv.response.plan;
  Eigen::MatrixXd dense(p.dense_length, p.state_dim);
  for (uint32_t t = 0; t < p.dense_length; ++t) {
    for (uint32_t d = 0; d < p.state_dim; ++d) dense(t, d) = p.dense_states[t * p.state_dim + d];
  }
  const uint32_t rows =
      p.action_dim > 0 ? static_cast<uint32_t>(p.actions.size()) / p.action_dim : 0;
  plan_actions_.resize(rows, p.action_dim);
  for (uint32_t t = 0; t < rows; ++t) {
    for (uint32_t d = 0; d < p.action_dim; ++d) {
      plan_actions_(t, d) = p.actions[static_cast<size_t>(t) * p.action_dim + d];
    }
  }
  *out = PlanFollower(dense, episode_goal, free_radius_);
  *plan = p;
  return true;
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
  PlanFollower follower;
  int level = 0;
  std::string error;
  hmd_msgs::GoToGoalFeedback feedback;
  auto state = [](const hmd_msgs::Observation& o) {
    return Eigen::Vector4d(o.state[0], o.state[1], o.state[2], o.state[3]);
  };
  auto fullState = [](const hmd_msgs::Observation& o) {
    return std::vector<float>(o.state.begin(), o.state.begin() + 4);
  };
  hmd_msgs::GetPlan::Request request;
  request.start = fullState(*observation);
  request.goal = goal->goal;
  request.level = goal->level;
  request.seed = goal->seed;
  hmd_msgs::Plan first_plan;
  if (!plan(request, target, &follower, &first_plan, &error)) return abort(error);
  auto startLevel = [](const hmd_msgs::Plan& p) {
    return p.levels.empty() ? 1 : static_cast<int>(p.levels.front().level);
  };
  level = startLevel(first_plan);
  // The same closed loop as hmd_eval: an HM-Diffuser plan is sized, so replans keep its route.
  std::optional<RouteKeeper> route;
  std::optional<hmd_sim::SceneSpec> scene;
  if (replan_every_ > 0 && first_plan.planner == "hmd" && first_plan.dense_length >= 2) {
    try {
      scene = hmd_sim::loadSceneSpec(first_plan.scene);
    } catch (const std::exception& e) {
      return abort("plan.scene '" + first_plan.scene + "': " + e.what());
    }
    PlanResult dense_route;
    dense_route.dense = follower.dense();
    route.emplace(dense_route, target, replan_lookahead_);
  }
  int since_plan = 0;
  bool reached = false;
  uint32_t steps_run = max_steps;
  for (uint32_t step = 0; step < max_steps; ++step) {
    if (server_->isPreemptRequested() || !ros::ok()) {
      result.message = "preempted";
      result.steps = step;
      server_->setPreempted(result, "preempted");
      return;
    }
    if (replan_every_ > 0 && step > 0 && step % static_cast<uint32_t>(replan_every_) == 0) {
      hmd_msgs::GetPlan::Request replan = request;
      replan.start = fullState(*observation);
      replan.seed = goal->seed * 1000003ULL + step;
      replan.steps = static_cast<uint32_t>(replan_steps_);
      replan.sampler = replan_steps_ > 0 ? "ddim" : "";
      replan.first_segment_only = true;
      if (route) {
        const RouteKeeper::Target aim = route->targetAt(static_cast<int>(step), scene->layout);
        replan.goal.assign(aim.goal.data(), aim.goal.data() + aim.goal.size());
        replan.budget_steps = static_cast<uint32_t>(aim.budget_steps);
      }
      hmd_msgs::Plan fresh;
      if (!plan(replan, target, &follower, &fresh, &error)) return abort(error);
      level = startLevel(fresh);
      since_plan = 0;
      ++feedback.replans;
    }
    Eigen::Vector2d command = follower.action(state(*observation), since_plan);
    if (use_plan_actions_ && since_plan < plan_actions_.rows() &&
        (state(*observation).head<2>() - target).norm() > free_radius_) {
      command = plan_actions_.row(since_plan).transpose();
    }
    hmd_msgs::Action action;
    action.header.stamp = ros::Time::now();
    action.data = {static_cast<float>(command.x()), static_cast<float>(command.y())};
    const uint64_t acted_at = observation->step;
    action_pub_.publish(action);
    observation = waitForObservation(
        [&](const hmd_msgs::Observation& o) { return o.episode != episode || o.step > acted_at; });
    if (!observation) return abort("the simulator stopped answering actions");
    if (observation->episode != episode) {
      return abort("the simulator was reset during the goal (episode " +
                   std::to_string(observation->episode) + ")");
    }
    ++since_plan;
    result.total_reward += observation->reward;
    const double distance = (state(*observation).head<2>() - target).norm();
    reached = reached || distance <= 0.5;
    feedback.step = step + 1;
    feedback.distance = static_cast<float>(distance);
    feedback.plan_level = level;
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
