// Return-maximising episodes through ROS: sim_node (lockstep, hopper) + planner_node (the
// committed tiny guided Diffuser) + controller_node, through the run_episode action. The nodes
// must run the same episode hmd_eval runs in process for the same seed and controller.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <hmd_msgs/GetInfo.h>
#include <hmd_msgs/GoToGoalAction.h>
#include <hmd_msgs/RunEpisodeAction.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <mutex>

#include "hmd_planner/evaluation/evaluation.h"

namespace {

using Client = actionlib::SimpleActionClient<hmd_msgs::RunEpisodeAction>;

class RunEpisodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ros::service::waitForService("reset", ros::Duration(60)));
    ASSERT_TRUE(ros::service::waitForService("get_plan", ros::Duration(60)));
    ASSERT_TRUE(waitUntil([this] { return client_.isServerConnected(); }, 60.0));
  }

  static bool waitUntil(const std::function<bool()>& reached, double seconds) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(seconds);
    while (!reached() && ros::WallTime::now() < deadline) ros::WallDuration(0.01).sleep();
    return reached();
  }

  //! Runs a goal to its end; the final state.
  actionlib::SimpleClientGoalState run(const hmd_msgs::RunEpisodeGoal& goal) {
    feedback_steps_ = 0;
    client_.sendGoal(goal, {}, {}, [this](const hmd_msgs::RunEpisodeFeedbackConstPtr& f) {
      ++feedback_steps_;
      last_feedback_ = *f;
    });
    EXPECT_TRUE(waitUntil([this] { return client_.getState().isDone(); }, 180.0));
    // Feedback and result travel on separate topics, so the result can arrive before the last
    // step's feedback has been handled (one full suite run saw 69 of 70).
    if (client_.getState() == actionlib::SimpleClientGoalState::SUCCEEDED) {
      const int steps = static_cast<int>(client_.getResult()->steps);
      waitUntil([this, steps] { return feedback_steps_ >= steps; }, 5.0);
    }
    return client_.getState();
  }

  Client client_{"run_episode", true};
  std::atomic<int> feedback_steps_{0};
  hmd_msgs::RunEpisodeFeedback last_feedback_;
};

TEST_F(RunEpisodeTest, RunsTheEpisodeHmdEvalRunsForTheSameSeed) {
  const auto planner =
      hmd_planner::loadPlanner(std::string(HMD_SOURCE_DIR) + "/test/models/tiny-hopper-diffuser");
  for (const char* controller : {"actions", "idm"}) {
    hmd_planner::EvalConfig config;
    config.seeds = 1;
    config.first_seed = 3;
    config.threads = 1;
    config.controller = controller;
    const hmd_planner::EpisodeResult expected = evaluate(*planner, config).episodes.front();

    hmd_msgs::RunEpisodeGoal goal;
    goal.seed = 3;
    goal.controller = controller;
    ASSERT_EQ(run(goal), actionlib::SimpleClientGoalState::SUCCEEDED)
        << client_.getResult()->message;
    const auto result = client_.getResult();
    EXPECT_EQ(static_cast<int>(result->steps), expected.steps) << controller;
    EXPECT_EQ(result->terminated, expected.terminated) << controller;
    EXPECT_NEAR(result->total_reward, expected.episode_return,
                1e-3 * std::max(1.0, std::abs(expected.episode_return)))
        << controller;
    EXPECT_NEAR(result->normalized_score, expected.score, 1e-2) << controller;
    EXPECT_GT(result->mean_decision_seconds, 0.0F);
    EXPECT_NE(result->message.find("normalized score: "), std::string::npos) << result->message;
    EXPECT_EQ(feedback_steps_.load(), static_cast<int>(result->steps));
    EXPECT_EQ(last_feedback_.step, result->steps);
    EXPECT_NEAR(last_feedback_.return_so_far, result->total_reward, 1e-3);
  }
}

// planner_node draws a hopper plan as the torso's path: planned heights, and x from the torso's
// tf when the plan was asked for (the observation has no x).
TEST_F(RunEpisodeTest, DrawsThePlanAsTheTorsoPath) {
  ros::NodeHandle nh;
  visualization_msgs::MarkerArray last;
  int arrays = 0;
  std::mutex mutex;
  const ros::Subscriber sub = nh.subscribe<visualization_msgs::MarkerArray>(
      "plan_levels", 10, [&](const visualization_msgs::MarkerArray::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        last = *m;
        ++arrays;
      });
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener(tf);
  // A 30-step episode of the tiny model can end before a fresh subscription is connected, and
  // the arrays published meanwhile are lost: connect first.
  ASSERT_TRUE(waitUntil([&] { return sub.getNumPublishers() > 0; }, 10.0));
  hmd_msgs::RunEpisodeGoal goal;
  goal.seed = 2;
  goal.max_steps = 30;
  ASSERT_EQ(run(goal), actionlib::SimpleClientGoalState::SUCCEEDED);
  ASSERT_TRUE(waitUntil(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return arrays >= 2;
      },
      10.0));
  // Wall-clock waits: under /use_sim_time the lockstep clock stands still between episodes.
  ASSERT_TRUE(waitUntil([&] { return tf.canTransform("world", "torso", ros::Time(0)); }, 10.0));
  const auto torso = tf.lookupTransform("world", "torso", ros::Time(0));
  std::lock_guard<std::mutex> lock(mutex);
  const visualization_msgs::Marker* dense = nullptr;
  for (const auto& m : last.markers) {
    if (m.ns == "level_1" && m.type == visualization_msgs::Marker::LINE_STRIP) dense = &m;
  }
  ASSERT_NE(dense, nullptr);
  ASSERT_GT(dense->points.size(), 1U);
  for (const auto& p : dense->points) {
    EXPECT_GT(p.z, 0.3);  // torso heights (a Maze2D plan is drawn at 0.05)
    EXPECT_LT(p.z, 2.5);
    EXPECT_TRUE(std::isfinite(p.x));
  }
  // The last plan started one step before the episode ended (at most a few centimetres).
  EXPECT_NEAR(dense->points.front().x, torso.transform.translation.x, 0.1);
}

TEST_F(RunEpisodeTest, StopsAtMaxSteps) {
  hmd_msgs::RunEpisodeGoal goal;
  goal.seed = 5;
  goal.max_steps = 3;
  ASSERT_EQ(run(goal), actionlib::SimpleClientGoalState::SUCCEEDED);
  EXPECT_LE(client_.getResult()->steps, 3U);
  EXPECT_EQ(last_feedback_.replans, client_.getResult()->steps - 1);
}

TEST_F(RunEpisodeTest, RefusesABadControllerAndGoToGoalOnAReturnSceneThenKeepsServing) {
  hmd_msgs::RunEpisodeGoal goal;
  goal.seed = 1;
  goal.controller = "pd";
  EXPECT_EQ(run(goal), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_NE(client_.getResult()->message.find("controller"), std::string::npos)
      << client_.getResult()->message;

  actionlib::SimpleActionClient<hmd_msgs::GoToGoalAction> go_to_goal("go_to_goal", true);
  ASSERT_TRUE(go_to_goal.waitForServer(ros::Duration(30)));
  hmd_msgs::GoToGoalGoal to_goal;
  to_goal.goal = {1.0F, 1.0F};
  go_to_goal.sendGoal(to_goal);
  ASSERT_TRUE(go_to_goal.waitForResult(ros::Duration(60)));
  EXPECT_EQ(go_to_goal.getState(), actionlib::SimpleClientGoalState::ABORTED);

  goal.controller = "";
  goal.max_steps = 2;
  EXPECT_EQ(run(goal), actionlib::SimpleClientGoalState::SUCCEEDED);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_run_episode");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  ros::shutdown();
  return result;
}
