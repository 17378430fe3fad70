// Integration test of replay_node (replay.test): a Maze2D trajectory brings up the scene's walls
// and its traced path; malformed trajectories and ones of another scene are refused and the node
// keeps drawing the next good one; only the last ~keep trajectories stay shown.
#include <gtest/gtest.h>
#include <hmd_msgs/Trajectory.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "hmd_sim/dataset_bag.h"

namespace {

using namespace std::chrono_literals;

class ReplayLink {
 public:
  ReplayLink() {
    scene_sub_ = nh_.subscribe("replay/scene", 10, &ReplayLink::onScene, this);
    paths_sub_ = nh_.subscribe("replay/trajectories", 10, &ReplayLink::onPaths, this);
    trajectory_pub_ = nh_.advertise<hmd_msgs::Trajectory>(hmd_sim::kTrajectoryTopic, 10);
  }

  bool connect() {
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    while (trajectory_pub_.getNumSubscribers() == 0 || scene_sub_.getNumPublishers() == 0 ||
           paths_sub_.getNumPublishers() == 0) {
      if (std::chrono::steady_clock::now() > deadline) return false;
      std::this_thread::sleep_for(10ms);
    }
    return true;
  }

  void send(const hmd_sim::TrajectoryRecord& record) {
    trajectory_pub_.publish(hmd_sim::toMessage(record));
  }

  //! Waits for the `count`-th trajectories message (1-based); false after `timeout`.
  bool waitPaths(size_t count, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return paths_.size() >= count; });
  }
  bool waitScene() {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, 5s, [&] { return !scenes_.empty(); });
  }
  std::vector<visualization_msgs::MarkerArray> paths() {
    std::lock_guard<std::mutex> lock(mutex_);
    return paths_;
  }
  std::vector<visualization_msgs::MarkerArray> scenes() {
    std::lock_guard<std::mutex> lock(mutex_);
    return scenes_;
  }

 private:
  void onScene(const visualization_msgs::MarkerArray::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    scenes_.push_back(*m);
    changed_.notify_all();
  }
  void onPaths(const visualization_msgs::MarkerArray::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    paths_.push_back(*m);
    changed_.notify_all();
  }

  ros::NodeHandle nh_;
  ros::Subscriber scene_sub_;
  ros::Subscriber paths_sub_;
  ros::Publisher trajectory_pub_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<visualization_msgs::MarkerArray> scenes_;
  std::vector<visualization_msgs::MarkerArray> paths_;
};

hmd_sim::TrajectoryRecord umazePath(uint64_t id, float y0) {
  hmd_sim::TrajectoryRecord r;
  r.scene = "maze2d-umaze";
  r.id = id;
  r.obs_dim = 4;
  r.action_dim = 2;
  r.goal = {1.0F, 1.0F};
  for (int t = 0; t < 3; ++t) {
    r.observations.insert(r.observations.end(), {1.0F, y0 + 0.1F * t, 0.0F, 0.0F});
    r.actions.insert(r.actions.end(), {0.0F, 0.0F});
    r.rewards.push_back(0.0F);
  }
  return r;
}

}  // namespace

TEST(ReplayNode, DrawsTheSceneAndPathsAndRefusesBadTrajectories) {
  ReplayLink link;
  ASSERT_TRUE(link.connect()) << "replay_node did not come up";

  link.send(umazePath(1, 1.0F));
  ASSERT_TRUE(link.waitPaths(1, 5s));
  ASSERT_TRUE(link.waitScene());
  // Maze2D's walls are world geoms: boxes in the world frame.
  const auto scene = link.scenes().front();
  ASSERT_FALSE(scene.markers.empty());
  for (const auto& m : scene.markers) EXPECT_EQ(m.header.frame_id, "world");
  const auto first = link.paths().back();
  ASSERT_EQ(first.markers.size(), 1U);
  ASSERT_EQ(first.markers[0].points.size(), 3U);
  EXPECT_FLOAT_EQ(first.markers[0].points[2].x, 1.0F);
  EXPECT_FLOAT_EQ(first.markers[0].points[2].y, 1.2F);
  EXPECT_DOUBLE_EQ(first.markers[0].points[2].z, 0.05);

  // Malformed (a missing observation) and another scene's: refused, nothing redrawn.
  hmd_sim::TrajectoryRecord malformed = umazePath(2, 1.0F);
  malformed.observations.resize(8);
  link.send(malformed);
  hmd_sim::TrajectoryRecord other = umazePath(3, 1.0F);
  other.scene = "maze2d-large";
  link.send(other);
  EXPECT_FALSE(link.waitPaths(2, 500ms));

  // The node keeps serving; with ~keep 2 the oldest of three paths is dropped.
  link.send(umazePath(4, 2.0F));
  ASSERT_TRUE(link.waitPaths(2, 5s));
  EXPECT_EQ(link.paths().back().markers.size(), 2U);
  link.send(umazePath(5, 3.0F));
  ASSERT_TRUE(link.waitPaths(3, 5s));
  const auto last = link.paths().back();
  ASSERT_EQ(last.markers.size(), 2U);
  EXPECT_FLOAT_EQ(last.markers[0].points[0].x, 1.0F);
  EXPECT_FLOAT_EQ(last.markers[0].points[0].y, 2.0F);
  EXPECT_FLOAT_EQ(last.markers[1].points[0].y, 3.0F);
  EXPECT_EQ(link.scenes().size(), 1U);  // published once, latched
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_replay_node");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  ros::shutdown();
  return result;
}
