// Integration tests of sim_node on a locomotion scene (lockstep), run by
// sim_node_hopper.test and sim_node_walker2d.test: reset -> actions -> observations of the
// scene's dims, joint states, tf of every body, termination when the walker falls, and bad input.
#include <gtest/gtest.h>
#include <hmd_msgs/Action.h>
#include <hmd_msgs/GetInfo.h>
#include <hmd_msgs/Observation.h>
#include <hmd_msgs/Reset.h>
#include <hmd_msgs/SetState.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <limits>
#include <mutex>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "sim_node_client.h"

namespace {

using namespace std::chrono_literals;

constexpr auto kReplyTimeout = 5s;
constexpr auto kSilence = 300ms;

//! What the launch file says the scene must look like.
struct Expected {
  std::string scene;
  int obs_dim = 0;
  int action_dim = 0;
  int state_dim = 0;
  double ref_min = 0.0;
  double ref_max = 0.0;
};

Expected g_expected;

//! The test's side of the node's topics and services.
class Link : public SimNodeClient {
 public:
  Link() {
    const auto no_delay = ros::TransportHints().tcpNoDelay();
    observation_sub_ = nh_.subscribe("observation", 5000, &Link::onObservation, this, no_delay);
    joint_sub_ = nh_.subscribe("joint_states", 5000, &Link::onJoints, this, no_delay);
    tf_sub_ = nh_.subscribe("/tf", 5000, &Link::onTf, this, no_delay);
    markers_sub_ = nh_.subscribe("scene_markers", 1, &Link::onMarkers, this);
  }

  bool connect() {
    return SimNodeClient::connect([this] {
      return observation_sub_.getNumPublishers() > 0 && joint_sub_.getNumPublishers() > 0 &&
             tf_sub_.getNumPublishers() > 0;
    });
  }

  //! Resets and waits for the reset's own observation, then forgets everything received so far.
  hmd_msgs::Observation resetAndSettle(uint64_t seed) {
    const hmd_msgs::Reset::Response res = reset({}, {}, seed);
    EXPECT_TRUE(res.success) << res.message;
    EXPECT_TRUE(waitFor([&] {
      for (const auto& o : observations_) {
        if (o.episode == res.observation.episode && o.header.stamp == res.observation.header.stamp)
          return true;
      }
      return false;
    }));
    clear();
    return res.observation;
  }

  //! Sends an action and waits for the observation of the next step.
  hmd_msgs::Observation step(const std::vector<float>& action, uint64_t expected_step) {
    act(action);
    hmd_msgs::Observation found;
    EXPECT_TRUE(waitFor([&] {
      for (const auto& o : observations_) {
        if (o.step == expected_step) {
          found = o;
          return true;
        }
      }
      return false;
    })) << "no observation of step "
        << expected_step;
    return found;
  }

  bool waitFor(const std::function<bool()>& holds) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, kReplyTimeout, holds);
  }

  size_t observationCount() {
    std::lock_guard<std::mutex> lock(mutex_);
    return observations_.size();
  }
  //! Waits until a joint state stamped like `observation` has arrived.
  bool waitForJointsOf(const hmd_msgs::Observation& observation) {
    return waitFor([&] {
      for (const auto& j : joints_) {
        if (j.header.stamp == observation.header.stamp) return true;
      }
      return false;
    });
  }
  std::vector<sensor_msgs::JointState> joints() {
    std::lock_guard<std::mutex> lock(mutex_);
    return joints_;
  }
  std::set<std::string> tfChildren() {
    std::lock_guard<std::mutex> lock(mutex_);
    return tf_children_;
  }
  visualization_msgs::MarkerArray markers() {
    std::lock_guard<std::mutex> lock(mutex_);
    return markers_;
  }
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    observations_.clear();
    joints_.clear();
  }

 private:
  template <typename T>
  void store(std::vector<T>& into, const T& value) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      into.push_back(value);
    }
    cv_.notify_all();
  }
  void onObservation(const hmd_msgs::Observation::ConstPtr& msg) { store(observations_, *msg); }
  void onJoints(const sensor_msgs::JointState::ConstPtr& msg) { store(joints_, *msg); }
  void onTf(const tf2_msgs::TFMessage::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& t : msg->transforms) tf_children_.insert(t.child_frame_id);
  }
  void onMarkers(const visualization_msgs::MarkerArray::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    markers_ = *msg;
  }

  ros::Subscriber observation_sub_, joint_sub_, tf_sub_, markers_sub_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<hmd_msgs::Observation> observations_;
  std::vector<sensor_msgs::JointState> joints_;
  std::set<std::string> tf_children_;
  visualization_msgs::MarkerArray markers_;
};

std::unique_ptr<Link> g_link;

class LocomotionSimNodeTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(link.connect()) << "sim_node did not come up"; }
  std::vector<float> zeroAction() const {
    return std::vector<float>(static_cast<size_t>(g_expected.action_dim), 0.0F);
  }
  Link& link = *g_link;
};

TEST_F(LocomotionSimNodeTest, GetInfoDescribesTheScene) {
  const hmd_msgs::GetInfo::Response info = link.info();
  EXPECT_EQ(info.scene, g_expected.scene);
  EXPECT_EQ(info.obs_dim, static_cast<uint32_t>(g_expected.obs_dim));
  EXPECT_EQ(info.action_dim, static_cast<uint32_t>(g_expected.action_dim));
  EXPECT_EQ(info.state_dim, static_cast<uint32_t>(g_expected.state_dim));
  EXPECT_NEAR(info.dt, 0.008, 1e-12);
  EXPECT_EQ(info.episode_steps, 1000U);
  EXPECT_TRUE(info.time_limit);
  EXPECT_FALSE(info.has_goal);
  EXPECT_TRUE(info.goal.empty());
  EXPECT_TRUE(info.layout.empty());
  EXPECT_DOUBLE_EQ(info.ref_min_score, g_expected.ref_min);
  EXPECT_DOUBLE_EQ(info.ref_max_score, g_expected.ref_max);
  ASSERT_EQ(info.obs_low.size(), static_cast<size_t>(g_expected.obs_dim));
  EXPECT_TRUE(std::isinf(info.obs_low[0]));
  EXPECT_FLOAT_EQ(info.obs_high.back(), 10.0F);
  ASSERT_EQ(info.action_low.size(), static_cast<size_t>(g_expected.action_dim));
  EXPECT_FLOAT_EQ(info.action_low[0], -1.0F);
  ASSERT_GE(info.joint_names.size(), 3U);
  EXPECT_EQ(info.joint_names[0], "rootx");
  EXPECT_EQ(info.joint_names[3], "thigh_joint");
}

TEST_F(LocomotionSimNodeTest, ActionsStepAndPublishObservationsJointsTfAndMarkers) {
  const hmd_msgs::Observation start = link.resetAndSettle(11);
  EXPECT_EQ(start.state.size(), static_cast<size_t>(g_expected.obs_dim));
  EXPECT_EQ(start.step, 0U);
  EXPECT_FALSE(start.done);
  // Standing at rest: the torso is 1.25 m up, within the reset noise.
  EXPECT_NEAR(start.state[0], 1.25, 0.006);
  std::vector<float> action = zeroAction();
  action[0] = 0.5F;
  hmd_msgs::Observation last;
  for (uint64_t t = 1; t <= 5; ++t) {
    last = link.step(action, t);
    ASSERT_EQ(last.state.size(), static_cast<size_t>(g_expected.obs_dim));
    EXPECT_TRUE(std::isfinite(last.reward));
    EXPECT_FALSE(last.terminated);
    EXPECT_FALSE(last.truncated);
    ASSERT_EQ(last.info_keys.size(), last.info_values.size());
  }
  EXPECT_EQ(last.info_keys, (std::vector<std::string>{"x_position", "x_velocity"}));
  EXPECT_NE(last.state, start.state);

  const hmd_msgs::GetInfo::Response info = link.info();
  EXPECT_EQ(info.step, 5U);
  ASSERT_TRUE(link.waitForJointsOf(last));
  const auto joints = link.joints();
  ASSERT_FALSE(joints.empty());
  EXPECT_EQ(joints.back().name, info.joint_names);
  EXPECT_EQ(joints.back().position.size(), info.joint_names.size());
  // The torso height (qpos[1] = rootz) is the observation's first entry.
  EXPECT_NEAR(joints.back().position[1], last.state[0], 1e-5);

  const std::set<std::string> frames = link.tfChildren();
  for (const char* body : {"torso", "thigh", "leg", "foot"}) {
    EXPECT_EQ(frames.count(body), 1U) << body;
  }
  const visualization_msgs::MarkerArray markers = link.markers();
  std::set<std::string> marker_frames;
  for (const auto& m : markers.markers) marker_frames.insert(m.header.frame_id);
  EXPECT_EQ(marker_frames.count("torso"), 1U);
  EXPECT_EQ(marker_frames.count("foot"), 1U);
  EXPECT_EQ(marker_frames.count("world"), 1U);  // the floor
}

TEST_F(LocomotionSimNodeTest, FallingTerminatesAndLaterActionsAreRefusedUntilReset) {
  link.resetAndSettle(2);
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> uniform(-1.0F, 1.0F);
  hmd_msgs::Observation last;
  uint64_t t = 0;
  while (!last.done && t < 1000) {
    std::vector<float> action = zeroAction();
    for (float& a : action) a = uniform(rng);
    last = link.step(action, ++t);
    ASSERT_FALSE(HasFailure()) << "step " << t;
  }
  ASSERT_TRUE(last.done) << "random actions kept the walker up for 1000 steps";
  EXPECT_TRUE(last.terminated) << "it fell: terminated, not truncated";
  EXPECT_FALSE(last.truncated);
  const hmd_msgs::GetInfo::Response ended = link.info();
  EXPECT_TRUE(ended.terminated);

  const size_t before = link.observationCount();
  link.act(zeroAction());
  const auto deadline = std::chrono::steady_clock::now() + kReplyTimeout;
  while (link.info().rejected_actions == ended.rejected_actions &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  std::this_thread::sleep_for(kSilence);
  EXPECT_EQ(link.info().rejected_actions, ended.rejected_actions + 1);
  EXPECT_EQ(link.observationCount(), before) << "an ended episode stepped";
  EXPECT_EQ(link.info().step, ended.step);

  const hmd_msgs::Observation fresh = link.resetAndSettle(3);
  EXPECT_FALSE(fresh.done);
  EXPECT_FALSE(link.step(zeroAction(), 1).done);
}

TEST_F(LocomotionSimNodeTest, SetStateAcceptsAFullStateAndJudgesTerminationOnIt) {
  link.resetAndSettle(0);
  std::vector<float> state(static_cast<size_t>(g_expected.state_dim), 0.0F);
  state[1] = 1.25F;
  state[0] = 2.0F;  // x: not part of the observation
  hmd_msgs::SetState::Response res = link.setState(state);
  ASSERT_TRUE(res.success) << res.message;
  EXPECT_FLOAT_EQ(res.observation.state[0], 1.25F);
  EXPECT_FALSE(res.observation.terminated);
  state[1] = 0.5F;  // below both walkers' healthy height
  res = link.setState(state);
  ASSERT_TRUE(res.success) << res.message;
  EXPECT_TRUE(res.observation.terminated);
  link.resetAndSettle(0);
}

TEST_F(LocomotionSimNodeTest, BadInputIsRefusedNamingTheFieldAndChangesNothing) {
  const hmd_msgs::Observation start = link.resetAndSettle(5);
  const hmd_msgs::GetInfo::Response before = link.info();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  link.act({0.1F});
  std::vector<float> bad = zeroAction();
  bad[0] = nan;
  link.act(bad);
  const auto deadline = std::chrono::steady_clock::now() + kReplyTimeout;
  while (link.info().rejected_actions < before.rejected_actions + 2 &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_EQ(link.info().rejected_actions, before.rejected_actions + 2);

  hmd_msgs::Reset::Response reset = link.reset({1.0F, 2.0F});
  EXPECT_FALSE(reset.success);
  EXPECT_NE(reset.message.find("start"), std::string::npos) << reset.message;
  reset = link.reset({}, {1.0F, 1.0F});
  EXPECT_FALSE(reset.success);
  EXPECT_NE(reset.message.find("has no goal"), std::string::npos) << reset.message;
  std::vector<float> state(static_cast<size_t>(g_expected.state_dim), 0.0F);
  state[3] = nan;
  hmd_msgs::SetState::Response set = link.setState(state);
  EXPECT_FALSE(set.success);
  EXPECT_NE(set.message.find("state"), std::string::npos) << set.message;
  set = link.setState({1.0F});
  EXPECT_FALSE(set.success);

  const hmd_msgs::GetInfo::Response after = link.info();
  EXPECT_EQ(after.episode, before.episode);
  EXPECT_EQ(after.step, before.step);
  EXPECT_EQ(after.total_steps, before.total_steps);
  // The node still serves: the next action steps from where the episode was.
  const hmd_msgs::Observation next = link.step(zeroAction(), 1);
  EXPECT_EQ(next.episode, start.episode);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_node_locomotion");
  ros::NodeHandle pnh("~");
  pnh.getParam("scene", g_expected.scene);
  pnh.getParam("obs_dim", g_expected.obs_dim);
  pnh.getParam("action_dim", g_expected.action_dim);
  pnh.getParam("state_dim", g_expected.state_dim);
  pnh.getParam("ref_min", g_expected.ref_min);
  pnh.getParam("ref_max", g_expected.ref_max);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  g_link = std::make_unique<Link>();
  const int result = RUN_ALL_TESTS();
  g_link.reset();
  ros::shutdown();
  return result;
}
