#include "hmd_sim/sim_node.h"

#include <geometry_msgs/TransformStamped.h>
#include <rosgraph_msgs/Clock.h>

#include <cmath>
#include <exception>
#include <stdexcept>
#include <vector>

#include "hmd_sim/maze_markers.h"

namespace hmd_sim {
namespace {

Eigen::VectorXd toEigen(const std::vector<float>& values) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(values.size()));
  for (size_t i = 0; i < values.size(); ++i) out[static_cast<Eigen::Index>(i)] = values[i];
  return out;
}

std::vector<float> toFloats(const Eigen::VectorXd& values) {
  std::vector<float> out(static_cast<size_t>(values.size()));
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    out[static_cast<size_t>(i)] = static_cast<float>(values[i]);
  }
  return out;
}

}  // namespace

SimMode parseSimMode(const std::string& text) {
  if (text == "lockstep") return SimMode::kLockstep;
  if (text == "realtime") return SimMode::kRealtime;
  throw std::invalid_argument("~mode must be 'lockstep' or 'realtime', got '" + text + "'");
}

SimNode::SimNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {}

bool SimNode::init() {
  const std::string scene = pnh_.param<std::string>("scene", "maze2d-large");
  const std::string mode = pnh_.param<std::string>("mode", "realtime");
  const double real_time_factor = pnh_.param("real_time_factor", 1.0);
  const int seed = pnh_.param("seed", 0);
  frame_id_ = pnh_.param<std::string>("frame_id", "world");

  try {
    mode_ = parseSimMode(mode);
  } catch (const std::invalid_argument& e) {
    ROS_FATAL("sim_node: %s", e.what());
    return false;
  }
  if (!std::isfinite(real_time_factor) || real_time_factor <= 0.0) {
    ROS_FATAL("sim_node: ~real_time_factor must be a positive number, got %g", real_time_factor);
    return false;
  }
  if (seed < 0) {
    ROS_FATAL("sim_node: ~seed must be non-negative, got %d", seed);
    return false;
  }
  if (frame_id_.empty()) {
    ROS_FATAL("sim_node: ~frame_id must not be empty");
    return false;
  }
  try {
    env_ = std::make_unique<Maze2dEnv>(scene);
    env_->reset(ResetRequest{static_cast<uint64_t>(seed), std::nullopt, std::nullopt});
  } catch (const std::exception& e) {
    ROS_FATAL("sim_node: cannot load ~scene '%s': %s", scene.c_str(), e.what());
    return false;
  }
  held_action_ = Eigen::VectorXd::Zero(env_->actionDim());
  ros::param::param("/use_sim_time", publish_clock_, false);

  observation_pub_ = nh_.advertise<hmd_msgs::Observation>("observation", 100);
  // Latched: in lockstep the clock only moves on actions, and a node that starts between two
  // actions (an action client waits for valid time) must still learn the current time.
  if (publish_clock_) clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 1, true);
  maze_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("maze", 1, /*latch=*/true);
  tf_broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();

  {
    std::lock_guard<std::mutex> lock(mutex_);
    publishMazeLocked();
    publishLocked(observationLocked(0.0));
  }

  reset_srv_ = nh_.advertiseService("reset", &SimNode::onReset, this);
  set_state_srv_ = nh_.advertiseService("set_state", &SimNode::onSetState, this);
  get_info_srv_ = nh_.advertiseService("get_info", &SimNode::onGetInfo, this);
  // Nagle's algorithm would hold back small action messages and cap the lockstep rate.
  action_sub_ =
      nh_.subscribe("action", 100, &SimNode::onAction, this, ros::TransportHints().tcpNoDelay());
  if (mode_ == SimMode::kRealtime) {
    // A wall timer: under /use_sim_time a ros::Timer would wait for the clock this node drives.
    timer_ = nh_.createWallTimer(ros::WallDuration(env_->dt() / real_time_factor),
                                 &SimNode::onTimer, this);
  }
  const std::string pacing = mode_ == SimMode::kRealtime
                                 ? "realtime x" + std::to_string(real_time_factor)
                                 : std::string("lockstep");
  ROS_INFO("sim_node: scene %s, %s, dt %g s, seed %d, frame %s%s", scene.c_str(), pacing.c_str(),
           env_->dt(), seed, frame_id_.c_str(), publish_clock_ ? ", publishing /clock" : "");
  return true;
}

void SimNode::onAction(const hmd_msgs::Action::ConstPtr& msg) {
  const Eigen::VectorXd action = toEigen(msg->data);
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    requireFiniteVector(action, env_->actionDim(), "action");
  } catch (const std::invalid_argument& e) {
    ++rejected_actions_;
    ROS_WARN_THROTTLE(1.0, "sim_node: refused an action (%s); %llu refused so far", e.what(),
                      static_cast<unsigned long long>(rejected_actions_));
    return;
  }
  if (mode_ == SimMode::kLockstep) {
    stepLocked(action);
  } else {
    held_action_ = action;
  }
}

void SimNode::onTimer(const ros::WallTimerEvent& /*event*/) {
  std::lock_guard<std::mutex> lock(mutex_);
  stepLocked(held_action_);
}

bool SimNode::onReset(hmd_msgs::Reset::Request& req, hmd_msgs::Reset::Response& res) {
  ResetRequest request;
  request.seed = req.seed;
  if (!req.start.empty()) request.start = toEigen(req.start);
  if (!req.goal.empty()) request.goal = toEigen(req.goal);

  std::lock_guard<std::mutex> lock(mutex_);
  const Eigen::VectorXd old_goal = env_->goal();
  try {
    env_->reset(request);
  } catch (const std::exception& e) {
    res.success = false;
    res.message = e.what();
    return true;
  }
  ++episode_;
  res.observation = observationLocked(0.0);
  publishLocked(res.observation);
  if (env_->goal() != old_goal) publishMazeLocked();
  res.success = true;
  res.message = "episode " + std::to_string(episode_) + " started";
  return true;
}

bool SimNode::onSetState(hmd_msgs::SetState::Request& req, hmd_msgs::SetState::Response& res) {
  const Eigen::VectorXd state = toEigen(req.state);
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    env_->setState(state);
  } catch (const std::exception& e) {
    res.success = false;
    res.message = e.what();
    return true;
  }
  res.observation = observationLocked(0.0);
  publishLocked(res.observation);
  res.success = true;
  res.message = "state set";
  return true;
}

bool SimNode::onGetInfo(hmd_msgs::GetInfo::Request& /*req*/, hmd_msgs::GetInfo::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  res.scene = env_->name();
  res.obs_dim = static_cast<uint32_t>(env_->obsDim());
  res.action_dim = static_cast<uint32_t>(env_->actionDim());
  res.dt = env_->dt();
  res.episode_steps = static_cast<uint32_t>(env_->episodeSteps());
  const Bounds obs_bounds = env_->observationBounds();
  const Bounds action_bounds = env_->actionBounds();
  res.obs_low = toFloats(obs_bounds.low);
  res.obs_high = toFloats(obs_bounds.high);
  res.action_low = toFloats(action_bounds.low);
  res.action_high = toFloats(action_bounds.high);
  res.goal = toFloats(env_->goal());
  const ReferenceScores scores = env_->referenceScores();
  res.ref_min_score = scores.min;
  res.ref_max_score = scores.max;
  res.layout = env_->layout().text();
  res.episode = episode_;
  res.step = static_cast<uint64_t>(env_->stepIndex());
  res.total_steps = total_steps_;
  res.rejected_actions = rejected_actions_;
  return true;
}

void SimNode::stepLocked(const Eigen::VectorXd& action) {
  StepResult result;
  try {
    result = env_->step(action);
  } catch (const std::exception& e) {
    ROS_ERROR_THROTTLE(1.0, "sim_node: physics step failed (%s); call reset to continue", e.what());
    return;
  }
  ++total_steps_;
  publishLocked(observationLocked(result.reward));
}

hmd_msgs::Observation SimNode::observationLocked(double reward) const {
  hmd_msgs::Observation observation;
  observation.header.stamp = simTimeLocked();
  observation.header.frame_id = frame_id_;
  observation.state = toFloats(env_->observation());
  observation.reward = static_cast<float>(reward);
  observation.done = env_->done();
  observation.step = static_cast<uint64_t>(env_->stepIndex());
  observation.episode = episode_;
  return observation;
}

void SimNode::publishLocked(const hmd_msgs::Observation& observation) {
  // The clock goes first so that a subscriber reading ros::Time::now() on the observation
  // already sees the new time.
  if (publish_clock_) {
    rosgraph_msgs::Clock clock;
    clock.clock = observation.header.stamp;
    clock_pub_.publish(clock);
  }
  observation_pub_.publish(observation);

  geometry_msgs::TransformStamped transform;
  transform.header = observation.header;
  transform.child_frame_id = kAgentFrame;
  transform.transform.translation.x = observation.state[0];
  transform.transform.translation.y = observation.state[1];
  transform.transform.rotation.w = 1.0;
  tf_broadcaster_->sendTransform(transform);
}

void SimNode::publishMazeLocked() {
  using P = Maze2dPhysics;
  visualization_msgs::MarkerArray markers;

  markers.markers.push_back(wallMarker(env_->layout(), frame_id_));

  visualization_msgs::Marker goal;
  goal.header.frame_id = frame_id_;
  goal.ns = "goal";
  goal.type = visualization_msgs::Marker::CYLINDER;
  goal.action = visualization_msgs::Marker::ADD;
  goal.pose.position.x = env_->goal()[0];
  goal.pose.position.y = env_->goal()[1];
  goal.pose.orientation.w = 1.0;
  goal.scale.x = 2.0 * P::kGoalRadius;
  goal.scale.y = 2.0 * P::kGoalRadius;
  goal.scale.z = 0.02;
  goal.color = rgba(0.1f, 0.8f, 0.2f, 0.6f);
  markers.markers.push_back(goal);

  // Drawn in the agent frame and re-transformed every frame, so it follows tf without being
  // republished per step.
  visualization_msgs::Marker agent;
  agent.header.frame_id = kAgentFrame;
  agent.ns = "agent";
  agent.type = visualization_msgs::Marker::SPHERE;
  agent.action = visualization_msgs::Marker::ADD;
  agent.pose.orientation.w = 1.0;
  agent.scale.x = agent.scale.y = agent.scale.z = 2.0 * P::kRadius;
  agent.color = rgba(0.2f, 0.6f, 1.0f, 1.0f);
  agent.frame_locked = true;
  markers.markers.push_back(agent);

  maze_pub_.publish(markers);
}

ros::Time SimNode::simTimeLocked() const {
  // Whole nanoseconds per step, so each step advances the clock by exactly the same amount.
  const int64_t dt_ns = std::llround(env_->dt() * 1e9);
  const int64_t offset_ns = std::llround(kStartOffset * 1e9);
  ros::Time time;
  time.fromNSec(static_cast<uint64_t>(offset_ns + static_cast<int64_t>(total_steps_) * dt_ns));
  return time;
}

}  // namespace hmd_sim
