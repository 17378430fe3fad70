#include "hmd_sim/ros/sim_node.h"

#include <geometry_msgs/TransformStamped.h>
#include <rosgraph_msgs/Clock.h>

#include <cmath>
#include <exception>
#include <stdexcept>
#include <vector>

#include "hmd_sim/ros/shape_markers.h"
#include "hmd_sim/scene_registry.h"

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
  time_limit_ = pnh_.param("time_limit", true);
  std::vector<std::string> skip_bodies;
  pnh_.param("tf_skip_bodies", skip_bodies, {});
  tf_skip_bodies_ = std::set<std::string>(skip_bodies.begin(), skip_bodies.end());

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
    env_ = makeEnv(scene);
  } catch (const std::exception& e) {
    ROS_FATAL("sim_node: cannot load ~scene '%s': %s", scene.c_str(), e.what());
    return false;
  }
  // ~task: the task set a scene with several scores (Kitchen: partial, mixed, complete); empty
  // keeps the scene's default.
  const std::string task = pnh_.param<std::string>("task", "");
  try {
    if (!task.empty()) env_->setTaskSet(task);
    env_->reset(ResetRequest{static_cast<uint64_t>(seed), std::nullopt, std::nullopt, time_limit_});
  } catch (const std::exception& e) {
    ROS_FATAL("sim_node: ~task '%s': %s", task.c_str(), e.what());
    return false;
  }
  held_action_ = Eigen::VectorXd::Zero(env_->actionDim());
  joint_names_ = env_->jointNames();
  ros::param::param("/use_sim_time", publish_clock_, false);

  observation_pub_ = nh_.advertise<hmd_msgs::Observation>("observation", 100);
  // Latched: in lockstep the clock only moves on actions, and a node that starts between two
  // actions (an action client waits for valid time) must still learn the current time.
  if (publish_clock_) clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 1, true);
  joint_state_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 100);
  scene_markers_pub_ =
      nh_.advertise<visualization_msgs::MarkerArray>("scene_markers", 1, /*latch=*/true);
  status_markers_pub_ =
      nh_.advertise<visualization_msgs::MarkerArray>("status_markers", 1, /*latch=*/true);
  tf_broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();

  {
    std::lock_guard<std::mutex> lock(mutex_);
    publishSceneMarkersLocked();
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
  ROS_INFO("sim_node: scene %s (obs %d, action %d), %s, dt %g s, seed %d, frame %s%s%s",
           scene.c_str(), env_->obsDim(), env_->actionDim(), pacing.c_str(), env_->dt(), seed,
           frame_id_.c_str(), time_limit_ ? "" : ", no time limit",
           publish_clock_ ? ", publishing /clock" : "");
  return true;
}

void SimNode::onAction(const hmd_msgs::Action::ConstPtr& msg) {
  const Eigen::VectorXd action = toEigen(msg->data);
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    requireFiniteVector(action, env_->actionDim(), "action");
  } catch (const std::invalid_argument& e) {
    refuseActionLocked(e.what());
    return;
  }
  if (mode_ == SimMode::kRealtime) {
    held_action_ = action;
    return;
  }
  if (env_->done()) {
    refuseActionLocked(std::string("the episode ") +
                       (env_->terminated() ? "terminated" : "reached its time limit") +
                       " at step " + std::to_string(env_->stepIndex()) + "; call reset");
    return;
  }
  stepLocked(action);
}

void SimNode::refuseActionLocked(const std::string& reason) {
  ++rejected_actions_;
  ROS_WARN_THROTTLE(1.0, "sim_node: refused an action (%s); %llu refused so far", reason.c_str(),
                    static_cast<unsigned long long>(rejected_actions_));
}

void SimNode::onTimer(const ros::WallTimerEvent& /*event*/) {
  std::lock_guard<std::mutex> lock(mutex_);
  // An ended episode holds still until the next reset.
  if (!env_->done()) stepLocked(held_action_);
}

bool SimNode::onReset(hmd_msgs::Reset::Request& req, hmd_msgs::Reset::Response& res) {
  ResetRequest request;
  request.seed = req.seed;
  request.time_limit = time_limit_ && !req.no_time_limit;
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
  if (env_->goal() != old_goal) publishSceneMarkersLocked();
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
  res.state_dim = static_cast<uint32_t>(env_->stateDim());
  res.dt = env_->dt();
  res.episode_steps = static_cast<uint32_t>(env_->episodeSteps());
  res.time_limit = env_->timeLimited();
  const Bounds obs_bounds = env_->observationBounds();
  const Bounds action_bounds = env_->actionBounds();
  res.obs_low = toFloats(obs_bounds.low);
  res.obs_high = toFloats(obs_bounds.high);
  res.action_low = toFloats(action_bounds.low);
  res.action_high = toFloats(action_bounds.high);
  res.has_goal = env_->hasGoal();
  res.goal = toFloats(env_->goal());
  const ReferenceScores scores = env_->referenceScores();
  res.ref_min_score = scores.min;
  res.ref_max_score = scores.max;
  res.layout = env_->layoutRows();
  res.joint_names = joint_names_;
  res.episode = episode_;
  res.step = static_cast<uint64_t>(env_->stepIndex());
  res.terminated = env_->terminated();
  res.truncated = env_->truncated();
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
  observation.terminated = env_->terminated();
  observation.truncated = env_->truncated();
  observation.done = env_->done();
  for (const auto& [key, value] : env_->info()) {
    observation.info_keys.push_back(key);
    observation.info_values.push_back(value);
  }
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

  sensor_msgs::JointState joints;
  joints.header = observation.header;
  joints.name = joint_names_;
  env_->jointStates(joints.position, joints.velocity);
  joint_state_pub_.publish(joints);

  const mjModel* model = env_->model();
  const mjData* data = env_->data();
  std::vector<geometry_msgs::TransformStamped> transforms;
  for (int body = 1; body < model->nbody; ++body) {
    geometry_msgs::TransformStamped transform;
    transform.header = observation.header;
    transform.child_frame_id = env_->bodyName(body);
    if (tf_skip_bodies_.count(transform.child_frame_id) > 0) continue;
    const mjtNum* pos = data->xpos + 3 * static_cast<ptrdiff_t>(body);
    const mjtNum* quat = data->xquat + 4 * static_cast<ptrdiff_t>(body);
    transform.transform.translation.x = pos[0];
    transform.transform.translation.y = pos[1];
    transform.transform.translation.z = pos[2];
    transform.transform.rotation.w = quat[0];
    transform.transform.rotation.x = quat[1];
    transform.transform.rotation.y = quat[2];
    transform.transform.rotation.z = quat[3];
    transforms.push_back(transform);
  }
  tf_broadcaster_->sendTransform(transforms);

  const std::vector<std::string> status = env_->statusLines();
  if (!status.empty()) {
    // One text marker above the scene; rviz shows it in the world frame.
    visualization_msgs::Marker text;
    text.header = observation.header;
    text.header.frame_id = frame_id_;
    text.ns = "status";
    text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    text.action = visualization_msgs::Marker::ADD;
    text.pose.position.z = kStatusHeight;
    text.pose.orientation.w = 1.0;
    text.scale.z = 0.06;
    text.color.r = text.color.g = text.color.b = 0.1F;
    text.color.a = 1.0F;
    for (const auto& line : status) text.text += (text.text.empty() ? "" : "\n") + line;
    visualization_msgs::MarkerArray markers;
    markers.markers.push_back(text);
    status_markers_pub_.publish(markers);
  }
}

void SimNode::publishSceneMarkersLocked() {
  visualization_msgs::MarkerArray markers;
  appendShapeMarkers(env_->geomShapes(), frame_id_, "geoms", markers);
  appendShapeMarkers(env_->goalShapes(), frame_id_, "goal", markers);
  scene_markers_pub_.publish(markers);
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
