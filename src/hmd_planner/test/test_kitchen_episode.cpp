// A return-maximising Kitchen episode through ROS: sim_node (lockstep, kitchen, task set
// partial) + planner_node (the committed tiny guided Diffuser) + controller_node, through the
// run_episode action. The nodes must run the episode hmd_eval runs in process for the same seed,
// report the task set's subtasks in the result's info, and draw the plan as the hand's path.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <hmd_msgs/RunEpisodeAction.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <string>

#include "hmd_planner/evaluation/evaluation.h"

namespace {

using Client = actionlib::SimpleActionClient<hmd_msgs::RunEpisodeAction>;

bool waitUntil(const std::function<bool()>& reached, double seconds) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(seconds);
  while (!reached() && ros::WallTime::now() < deadline) ros::WallDuration(0.01).sleep();
  return reached();
}

TEST(KitchenEpisode, RunsTheEpisodeHmdEvalRunsAndReportsTheTaskSetsSubtasks) {
  ASSERT_TRUE(ros::service::waitForService("reset", ros::Duration(60)));
  ASSERT_TRUE(ros::service::waitForService("get_plan", ros::Duration(60)));
  Client client("run_episode", true);
  ASSERT_TRUE(waitUntil([&] { return client.isServerConnected(); }, 60.0));
  ros::NodeHandle nh;
  visualization_msgs::MarkerArray last_plan;
  int plans_drawn = 0;
  std::mutex mutex;
  const ros::Subscriber sub = nh.subscribe<visualization_msgs::MarkerArray>(
      "plan_levels", 10, [&](const visualization_msgs::MarkerArray::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        last_plan = *m;
        ++plans_drawn;
      });

  const auto planner =
      hmd_planner::loadPlanner(std::string(HMD_SOURCE_DIR) + "/test/models/tiny-kitchen-diffuser");
  hmd_planner::EvalConfig config;
  config.task = "partial";
  config.seeds = 1;
  config.first_seed = 3;
  config.threads = 1;
  const hmd_planner::EpisodeResult expected = evaluate(*planner, config).episodes.front();

  hmd_msgs::RunEpisodeGoal goal;
  goal.seed = 3;
  client.sendGoal(goal);
  ASSERT_TRUE(waitUntil([&] { return client.getState().isDone(); }, 240.0));
  ASSERT_EQ(client.getState(), actionlib::SimpleClientGoalState::SUCCEEDED)
      << client.getResult()->message;
  const auto result = client.getResult();
  EXPECT_EQ(static_cast<int>(result->steps), expected.steps);
  EXPECT_EQ(result->terminated, expected.terminated);
  EXPECT_NEAR(result->total_reward, expected.episode_return, 1e-3);
  EXPECT_NEAR(result->normalized_score, expected.score, 1e-2);

  // partial's four subtasks as done_<name>, and completed: each done subtask earned one reward.
  ASSERT_EQ(result->info_keys.size(), result->info_values.size());
  std::map<std::string, double> info;
  for (size_t i = 0; i < result->info_keys.size(); ++i) {
    info[result->info_keys[i]] = result->info_values[i];
  }
  double done = 0.0;
  for (const char* subtask : {"microwave", "kettle", "light_switch", "slide_cabinet"}) {
    const auto found = info.find(std::string("done_") + subtask);
    ASSERT_NE(found, info.end()) << subtask;
    EXPECT_TRUE(found->second == 0.0 || found->second == 1.0) << subtask << " " << found->second;
    done += found->second;
  }
  EXPECT_EQ(info.count("done_bottom_burner"), 0U);  // mixed's, not partial's
  ASSERT_EQ(info.count("completed"), 1U);
  EXPECT_DOUBLE_EQ(info.at("completed"), done);
  EXPECT_DOUBLE_EQ(result->total_reward, done);

  // The plan is drawn as the hand's path: finite points over the kitchen's floor, below 3 m.
  ASSERT_TRUE(waitUntil(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return plans_drawn >= 1;
      },
      10.0));
  std::lock_guard<std::mutex> lock(mutex);
  const visualization_msgs::Marker* dense = nullptr;
  for (const auto& m : last_plan.markers) {
    if (m.ns == "level_1" && m.type == visualization_msgs::Marker::LINE_STRIP) dense = &m;
  }
  ASSERT_NE(dense, nullptr);
  ASSERT_GT(dense->points.size(), 1U);
  for (const auto& p : dense->points) {
    EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
    EXPECT_GT(p.z, 0.0);
    EXPECT_LT(p.z, 3.0);
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_kitchen_episode");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  ros::shutdown();
  return result;
}
