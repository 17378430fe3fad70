// Integration test of sim_node on the kitchen (sim_node_kitchen.test): the task set from ~task
// in the observation's goal and the status text, and the Panda's links in tf from
// robot_state_publisher (URDF + joint_states) exactly where the simulator has its bodies.
#include <gtest/gtest.h>
#include <hmd_msgs/Observation.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "hmd_sim/scenes/kitchen/kitchen_env.h"
#include "sim_node_client.h"

namespace {

using namespace std::chrono_literals;

class KitchenLink : public SimNodeClient {
 public:
  KitchenLink() {
    observation_sub_ = nh_.subscribe("observation", 100, &KitchenLink::onObservation, this);
    status_sub_ = nh_.subscribe("status_markers", 10, &KitchenLink::onStatus, this);
  }
  bool connect() {
    return SimNodeClient::connect([this] {
      return observation_sub_.getNumPublishers() > 0 && status_sub_.getNumPublishers() > 0;
    });
  }
  //! The observation of step `step` of the current episode.
  bool waitForStep(uint64_t step, hmd_msgs::Observation& found) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, 5s, [&] {
      for (const auto& o : observations_) {
        if (o.step == step && o.episode == episode_) {
          found = o;
          return true;
        }
      }
      return false;
    });
  }
  std::string lastStatus() {
    std::lock_guard<std::mutex> lock(mutex_);
    return status_;
  }
  void setEpisode(uint64_t episode) {
    std::lock_guard<std::mutex> lock(mutex_);
    episode_ = episode;
    observations_.clear();
  }

 private:
  void onObservation(const hmd_msgs::Observation& o) {
    std::lock_guard<std::mutex> lock(mutex_);
    observations_.push_back(o);
    cv_.notify_all();
  }
  void onStatus(const visualization_msgs::MarkerArray& markers) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!markers.markers.empty()) status_ = markers.markers.front().text;
  }

  ros::Subscriber observation_sub_;
  ros::Subscriber status_sub_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<hmd_msgs::Observation> observations_;
  std::string status_;
  uint64_t episode_ = 0;
};

}  // namespace

TEST(KitchenSimNode, ScoresTheTaskSetAndPosesThePandaThroughTheUrdf) {
  KitchenLink link;
  // Listening from the start: /tf is not latched, so the steps' transforms must be heard live.
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  ASSERT_TRUE(link.connect()) << "sim_node did not come up";
  const hmd_msgs::GetInfo::Response info = link.info();
  EXPECT_EQ(info.scene, "kitchen");
  EXPECT_EQ(info.obs_dim, 60U);
  EXPECT_EQ(info.action_dim, 9U);

  const hmd_msgs::Reset::Response reset = link.reset({}, {}, 4);
  ASSERT_TRUE(reset.success) << reset.message;
  link.setEpisode(reset.observation.episode);
  EXPECT_FLOAT_EQ(reset.observation.state[30 + 11], -0.88F);  // mixed: the bottom burner
  EXPECT_FLOAT_EQ(reset.observation.state[30 + 19], 0.0F);    // not the slide cabinet

  // Steps lifting the shoulder until tf has this step's transform (the listener's subscription
  // may still be connecting for the first steps: /tf is not latched).
  std::vector<float> action(9, 0.0F);
  action[1] = 0.1F;
  hmd_msgs::Observation last;
  geometry_msgs::TransformStamped transform;
  std::string why;
  int steps = 0;
  bool found = false;
  while (!found && steps < 40) {
    link.act(action);
    ++steps;
    ASSERT_TRUE(link.waitForStep(static_cast<uint64_t>(steps), last)) << "no step " << steps;
    // Sim time stands still between steps in lockstep, so wait in wall time, not with tf's
    // (sim-time) timeout.
    for (int attempt = 0; attempt < 20 && !found; ++attempt) {
      try {
        transform = buffer.lookupTransform("world", "panda0_hand", last.header.stamp);
        found = true;
      } catch (const tf2::TransformException& e) {
        why = e.what();
        std::this_thread::sleep_for(50ms);
      }
    }
  }
  ASSERT_TRUE(found) << "no world -> panda0_hand transform in " << steps << " steps: " << why;
  // The same reset and actions in the library give the simulator's pose.
  hmd_sim::KitchenEnv env("kitchen");
  env.setTaskSet("mixed");
  hmd_sim::ResetRequest request;
  request.seed = 4;
  env.reset(request);
  Eigen::VectorXd library_action = Eigen::VectorXd::Zero(9);
  library_action[1] = 0.1;
  for (int step = 0; step < steps; ++step) env.step(library_action);
  const int hand = mj_name2id(env.model(), mjOBJ_BODY, "panda0_hand");
  const mjtNum* expected = env.data()->xpos + 3 * hand;
  // Within a millimetre (measured: 0.2 mm).
  EXPECT_NEAR(transform.transform.translation.x, expected[0], 1e-3);
  EXPECT_NEAR(transform.transform.translation.y, expected[1], 1e-3);
  EXPECT_NEAR(transform.transform.translation.z, expected[2], 1e-3);

  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (link.lastStatus().empty() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_EQ(link.lastStatus().rfind("task set mixed: 0 of 4 done", 0), 0U) << link.lastStatus();
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_node_kitchen");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  ros::shutdown();
  return result;
}
