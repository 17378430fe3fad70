// Integration tests of sim_node (lockstep mode, /use_sim_time true), run by sim_node.test.
#include <gtest/gtest.h>
#include <hmd_msgs/Action.h>
#include <hmd_msgs/GetInfo.h>
#include <hmd_msgs/Observation.h>
#include <hmd_msgs/Reset.h>
#include <hmd_msgs/SetState.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include <chrono>
#include <condition_variable>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "sim_node_client.h"

namespace {

using namespace std::chrono_literals;

constexpr auto kReplyTimeout = 5s;
// How long a refused input is given to (wrongly) produce an observation.
constexpr auto kSilence = 300ms;
constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr uint64_t kDtNs = 10000000;  // 0.01 s

//! What the test reads from the scene file the node was started with.
struct SceneFile {
  std::vector<std::string> layout;
  int episode_steps = 0;
  double ref_min = 0.0;
  double ref_max = 0.0;
};

// The scene files are simple enough to read line by line; the test links no YAML parser.
SceneFile readSceneFile(const std::string& path) {
  SceneFile scene;
  std::ifstream in(path);
  std::string line;
  const auto valueOf = [&](const std::string& key) { return line.substr(key.size()); };
  while (std::getline(in, line)) {
    const size_t quote = line.find("- \"");
    if (quote != std::string::npos) {
      const size_t begin = quote + 3;
      scene.layout.push_back(line.substr(begin, line.rfind('"') - begin));
    } else if (line.rfind("episode_steps:", 0) == 0) {
      scene.episode_steps = std::stoi(valueOf("episode_steps:"));
    } else if (line.rfind("ref_min_score:", 0) == 0) {
      scene.ref_min = std::stod(valueOf("ref_min_score:"));
    } else if (line.rfind("ref_max_score:", 0) == 0) {
      scene.ref_max = std::stod(valueOf("ref_max_score:"));
    }
  }
  return scene;
}

//! The test's side of every topic and service of the node, shared by all tests so that
//! connections are made once.
class SimLink : public SimNodeClient {
 public:
  SimLink() {
    ros::TransportHints no_delay = ros::TransportHints().tcpNoDelay();
    observation_sub_ = nh_.subscribe("observation", 1000, &SimLink::onObservation, this, no_delay);
    clock_sub_ = nh_.subscribe("/clock", 1000, &SimLink::onClock, this, no_delay);
  }

  //! Waits for the services and for both directions of the topics.
  bool connect() {
    return SimNodeClient::connect([this] {
      return observation_sub_.getNumPublishers() > 0 && clock_sub_.getNumPublishers() > 0;
    });
  }

  //! Resets to `start` and waits for the reset's own observation, so that every later
  //! observation answers something the test did afterwards.
  hmd_msgs::Observation resetAndSettle(const std::vector<float>& start,
                                       const std::vector<float>& goal = {}) {
    const hmd_msgs::Reset::Response res = reset(start, goal);
    EXPECT_TRUE(res.success) << res.message;
    EXPECT_TRUE(waitForObservation([&](const hmd_msgs::Observation& o) {
      return o.episode == res.observation.episode && o.header.stamp == res.observation.header.stamp;
    }));
    clearObservations();
    return res.observation;
  }

  bool waitForObservation(const std::function<bool(const hmd_msgs::Observation&)>& match) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, kReplyTimeout, [&] {
      for (const auto& o : observations_) {
        if (match(o)) return true;
      }
      return false;
    });
  }

  //! Waits until `count` observations have arrived since the last clear.
  bool waitForObservations(size_t count) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, kReplyTimeout, [&] { return observations_.size() >= count; });
  }

  std::vector<hmd_msgs::Observation> observations() {
    std::lock_guard<std::mutex> lock(mutex_);
    return observations_;
  }

  void clearObservations() {
    std::lock_guard<std::mutex> lock(mutex_);
    observations_.clear();
  }

  std::vector<ros::Time> clocks() {
    std::lock_guard<std::mutex> lock(mutex_);
    return clocks_;
  }

  bool waitForClock(const ros::Time& time) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, kReplyTimeout,
                        [&] { return !clocks_.empty() && clocks_.back() == time; });
  }

 private:
  void onObservation(const hmd_msgs::Observation::ConstPtr& msg) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      observations_.push_back(*msg);
    }
    cv_.notify_all();
  }

  void onClock(const rosgraph_msgs::Clock::ConstPtr& msg) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      clocks_.push_back(msg->clock);
    }
    cv_.notify_all();
  }

  ros::Subscriber observation_sub_;
  ros::Subscriber clock_sub_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<hmd_msgs::Observation> observations_;
  std::vector<ros::Time> clocks_;
};

std::unique_ptr<SimLink> g_link;

void expectState(const std::vector<float>& actual, const std::vector<float>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(actual[i], expected[i], 1e-6) << i;
}

class SimNodeTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(link.connect()) << "sim_node did not come up"; }

  SimLink& link = *g_link;
};

TEST_F(SimNodeTest, ResetWithStartSetsState) {
  const hmd_msgs::Reset::Response first = link.reset({1.0f, 1.0f});
  ASSERT_TRUE(first.success) << first.message;
  expectState(first.observation.state, {1.0f, 1.0f, 0.0f, 0.0f});
  EXPECT_EQ(first.observation.step, 0u);
  EXPECT_EQ(first.observation.reward, 0.0f);
  EXPECT_FALSE(first.observation.done);
  EXPECT_EQ(first.observation.header.frame_id, "world");
  ASSERT_TRUE(link.waitForObservation([&](const hmd_msgs::Observation& o) {
    return o.episode == first.observation.episode && o.state == first.observation.state;
  })) << "the reset was not published on observation";

  const hmd_msgs::Reset::Response second = link.reset({2.0f, 1.0f, 0.5f, -0.5f}, {3.0f, 3.0f});
  ASSERT_TRUE(second.success) << second.message;
  expectState(second.observation.state, {2.0f, 1.0f, 0.5f, -0.5f});
  EXPECT_EQ(second.observation.episode, first.observation.episode + 1);
  const hmd_msgs::GetInfo::Response info = link.info();
  expectState(info.goal, {3.0f, 3.0f});
  EXPECT_EQ(info.episode, second.observation.episode);
  EXPECT_EQ(info.step, 0u);

  // An empty goal brings back the scene's 'G' cell (7, 9) of maze2d-large.
  ASSERT_TRUE(link.reset({1.0f, 1.0f}).success);
  expectState(link.info().goal, {7.0f, 9.0f});
}

TEST_F(SimNodeTest, ValidActionStepsExactlyOnce) {
  const hmd_msgs::Observation start = link.resetAndSettle({1.0f, 1.0f});
  const hmd_msgs::GetInfo::Response before = link.info();

  link.act({1.0f, 0.5f});
  ASSERT_TRUE(link.waitForObservations(1));
  std::this_thread::sleep_for(kSilence);
  const std::vector<hmd_msgs::Observation> observations = link.observations();
  ASSERT_EQ(observations.size(), 1u) << "one action must give exactly one observation";
  const hmd_msgs::Observation& o = observations[0];
  EXPECT_EQ(o.step, start.step + 1);
  EXPECT_EQ(o.episode, start.episode);
  EXPECT_GT(o.state[0], 1.0f);
  EXPECT_GT(o.state[1], 1.0f);
  EXPECT_GT(o.state[2], 0.0f);
  EXPECT_GT(o.state[3], 0.0f);

  const hmd_msgs::GetInfo::Response after = link.info();
  EXPECT_EQ(after.step, before.step + 1);
  EXPECT_EQ(after.total_steps, before.total_steps + 1);

  link.clearObservations();
  link.act({1.0f, 0.5f});
  ASSERT_TRUE(link.waitForObservations(1));
  EXPECT_EQ(link.observations()[0].step, start.step + 2);
  EXPECT_GT(link.observations()[0].state[0], o.state[0]);
}

TEST_F(SimNodeTest, GetInfoDescribesTheScene) {
  std::string scene_file;
  ASSERT_TRUE(ros::param::get("~scene_file", scene_file)) << "sim_node.test sets ~scene_file";
  const SceneFile scene = readSceneFile(scene_file);
  ASSERT_FALSE(scene.layout.empty()) << scene_file;
  const float rows = static_cast<float>(scene.layout.size());
  const float cols = static_cast<float>(scene.layout[0].size());

  const hmd_msgs::Observation start = link.resetAndSettle({1.0f, 1.0f});
  const hmd_msgs::GetInfo::Response info = link.info();
  EXPECT_EQ(info.scene, "maze2d-large");
  EXPECT_EQ(info.episode, start.episode);
  EXPECT_EQ(info.obs_dim, 4u);
  EXPECT_EQ(info.action_dim, 2u);
  EXPECT_DOUBLE_EQ(info.dt, 0.01);
  EXPECT_EQ(info.episode_steps, static_cast<uint32_t>(scene.episode_steps));
  EXPECT_EQ(info.layout, scene.layout);
  expectState(info.obs_low, {-0.5f, -0.5f, -5.0f, -5.0f});
  expectState(info.obs_high, {rows - 0.5f, cols - 0.5f, 5.0f, 5.0f});
  expectState(info.action_low, {-1.0f, -1.0f});
  expectState(info.action_high, {1.0f, 1.0f});
  expectState(info.goal, {7.0f, 9.0f});
  EXPECT_DOUBLE_EQ(info.ref_min_score, scene.ref_min);
  EXPECT_DOUBLE_EQ(info.ref_max_score, scene.ref_max);
  EXPECT_EQ(info.step, 0u);
  EXPECT_GE(info.total_steps, info.step);
}

TEST_F(SimNodeTest, ClockAdvancesByDtAndNeverGoesBack) {
  const hmd_msgs::Observation start = link.resetAndSettle({1.0f, 1.0f});
  ASSERT_TRUE(link.waitForClock(start.header.stamp));
  EXPECT_GE(start.header.stamp.toSec(), 1.0) << "time starts after the 1 s offset";

  ros::Time previous = start.header.stamp;
  for (int i = 0; i < 3; ++i) {
    link.clearObservations();
    link.act({0.5f, 0.0f});
    ASSERT_TRUE(link.waitForObservations(1));
    const ros::Time stamp = link.observations()[0].header.stamp;
    EXPECT_EQ(stamp.toNSec() - previous.toNSec(), kDtNs);
    ASSERT_TRUE(link.waitForClock(stamp)) << "/clock must follow the observation stamps";
    previous = stamp;
  }

  const hmd_msgs::Reset::Response reset = link.reset({1.0f, 1.0f});
  ASSERT_TRUE(reset.success);
  EXPECT_EQ(reset.observation.header.stamp, previous) << "a reset must not rewind time";
  ASSERT_TRUE(link.waitForClock(previous));

  const std::vector<ros::Time> clocks = link.clocks();
  for (size_t i = 1; i < clocks.size(); ++i) {
    EXPECT_GE(clocks[i], clocks[i - 1]) << "clock went back at message " << i;
  }
}

TEST_F(SimNodeTest, BadActionsAreRefusedAndChangeNothing) {
  link.resetAndSettle({1.0f, 1.0f});
  const hmd_msgs::GetInfo::Response before = link.info();

  const std::vector<std::vector<float>> bad_actions = {
      {1.0f, 0.0f, 0.0f}, {0.5f}, {}, {kNan, 0.0f}, {0.0f, kInf}, {-kInf, kNan}};
  for (size_t i = 0; i < bad_actions.size(); ++i) {
    SCOPED_TRACE("bad action " + std::to_string(i));
    link.act(bad_actions[i]);
    // Wait until the node has handled the action (the count moves), however slow the machine.
    hmd_msgs::GetInfo::Response now = link.info();
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (now.rejected_actions < before.rejected_actions + i + 1 &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(10ms);
      now = link.info();
    }
    std::this_thread::sleep_for(kSilence);
    EXPECT_TRUE(link.observations().empty()) << "a refused action produced an observation";
    now = link.info();
    EXPECT_EQ(now.step, before.step);
    EXPECT_EQ(now.total_steps, before.total_steps);
    EXPECT_EQ(now.rejected_actions, before.rejected_actions + i + 1);
  }

  // Had any refused action pushed the agent, a zero action would not leave it at rest.
  link.act({0.0f, 0.0f});
  ASSERT_TRUE(link.waitForObservations(1));
  const hmd_msgs::Observation o = link.observations()[0];
  EXPECT_EQ(o.step, before.step + 1);
  expectState(o.state, {1.0f, 1.0f, 0.0f, 0.0f});
}

TEST_F(SimNodeTest, BadRequestsFailWithReasonAndChangeNothing) {
  const hmd_msgs::Observation start = link.resetAndSettle({1.0f, 1.0f});
  const hmd_msgs::GetInfo::Response before = link.info();

  struct BadReset {
    std::vector<float> start;
    std::vector<float> goal;
    std::string reason;  // part of the expected message
  };
  const std::vector<BadReset> bad_resets = {
      {{0.0f, 0.0f}, {}, "wall cell (0, 0)"},
      {{1.0f, 5.0f, 0.0f, 0.0f}, {}, "wall cell (1, 5)"},
      {{-3.0f, 2.0f}, {}, "off the map"},
      {{1.0f, 40.0f}, {}, "off the map"},
      {{1.0f, 1.0f, 0.0f}, {}, "expected 2"},
      {{kNan, 1.0f}, {}, "not finite"},
      {{1.0f, 1.0f, kInf, 0.0f}, {}, "not finite"},
      {{1.0f, 1.0f}, {0.0f, 5.0f}, "wall cell (0, 5)"},
      {{1.0f, 1.0f}, {100.0f, 100.0f}, "off the map"},
      {{1.0f, 1.0f}, {1.0f}, "goal: expected 2"},
      {{1.0f, 1.0f}, {kNan, 1.0f}, "not finite"},
  };
  for (const BadReset& bad : bad_resets) {
    const hmd_msgs::Reset::Response res = link.reset(bad.start, bad.goal);
    EXPECT_FALSE(res.success) << bad.reason;
    EXPECT_NE(res.message.find(bad.reason), std::string::npos)
        << "'" << res.message << "' should contain '" << bad.reason << "'";
  }

  struct BadState {
    std::vector<float> state;
    std::string reason;
  };
  const std::vector<BadState> bad_states = {
      {{1.0f, 1.0f, 0.0f}, "expected 4"},
      {{}, "expected 4"},
      {{0.0f, 0.0f, 0.0f, 0.0f}, "wall cell (0, 0)"},
      {{1.0f, kNan, 0.0f, 0.0f}, "not finite"},
      {{-2.0f, 1.0f, 0.0f, 0.0f}, "off the map"},
  };
  for (const BadState& bad : bad_states) {
    const hmd_msgs::SetState::Response res = link.setState(bad.state);
    EXPECT_FALSE(res.success) << bad.reason;
    EXPECT_NE(res.message.find(bad.reason), std::string::npos)
        << "'" << res.message << "' should contain '" << bad.reason << "'";
  }

  std::this_thread::sleep_for(kSilence);
  EXPECT_TRUE(link.observations().empty()) << "a failed request published an observation";
  const hmd_msgs::GetInfo::Response after = link.info();
  EXPECT_EQ(after.step, before.step);
  EXPECT_EQ(after.total_steps, before.total_steps);
  EXPECT_EQ(after.goal, before.goal);

  // The state is still the one before the bad requests and the node still serves.
  link.act({0.0f, 0.0f});
  ASSERT_TRUE(link.waitForObservations(1));
  const hmd_msgs::Observation stepped = link.observations()[0];
  EXPECT_EQ(stepped.step, start.step + 1);
  EXPECT_EQ(stepped.episode, start.episode) << "a failed reset started an episode";
  expectState(stepped.state, {1.0f, 1.0f, 0.0f, 0.0f});

  const hmd_msgs::Observation again = link.resetAndSettle({3.0f, 1.0f}, {3.0f, 3.0f});
  EXPECT_EQ(again.episode, start.episode + 1);
  link.act({0.0f, 1.0f});
  ASSERT_TRUE(link.waitForObservations(1));
  EXPECT_EQ(link.observations()[0].step, 1u);
  EXPECT_GT(link.observations()[0].state[1], 1.0f);
}

TEST_F(SimNodeTest, SetStateKeepsEpisodeAndStep) {
  const hmd_msgs::Observation start = link.resetAndSettle({1.0f, 1.0f});
  link.act({1.0f, 0.0f});
  ASSERT_TRUE(link.waitForObservations(1));
  link.clearObservations();

  const hmd_msgs::SetState::Response res = link.setState({2.0f, 1.0f, 0.0f, 0.3f});
  ASSERT_TRUE(res.success) << res.message;
  expectState(res.observation.state, {2.0f, 1.0f, 0.0f, 0.3f});
  EXPECT_EQ(res.observation.step, start.step + 1);
  EXPECT_EQ(res.observation.episode, start.episode);
  ASSERT_TRUE(link.waitForObservations(1)) << "set_state was not published on observation";
  expectState(link.observations()[0].state, {2.0f, 1.0f, 0.0f, 0.3f});
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_node");
  g_link = std::make_unique<SimLink>();
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  g_link.reset();
  ros::shutdown();
  return result;
}
