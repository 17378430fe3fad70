// Closed loop through ROS: sim_node (lockstep) + planner_node + controller_node on maze2d-umaze.
// Seeds 0 and 8 are starts the committed tiny model reaches in `hmd_eval` (first arrival 106 and
// 166 of 300 steps); the same seeds through the nodes must reach the goal too.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <hmd_msgs/GetInfo.h>
#include <hmd_msgs/GoToGoalAction.h>
#include <hmd_msgs/Reset.h>
#include <ros/ros.h>

#include <atomic>
#include <functional>

#include "hmd_planner/evaluation/evaluation.h"
#include "hmd_sim/scene_registry.h"

namespace {

using Client = actionlib::SimpleActionClient<hmd_msgs::GoToGoalAction>;

class GoToGoalTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ros::service::waitForService("reset", ros::Duration(60)));
    ASSERT_TRUE(ros::service::waitForService("get_plan", ros::Duration(60)));
    hmd_msgs::GetInfo info;
    ASSERT_TRUE(ros::service::call("get_info", info));
    episode_steps_ = info.response.episode_steps;
    scene_ = hmd_sim::makeSceneAdapter(info.response.scene);
    ASSERT_TRUE(waitUntil([this] { return client_.isServerConnected(); }, 60.0));
  }

  //! Resets the simulator to the seed's evaluation start; returns the goal for the action.
  //! `no_time_limit`: the episode runs past episode_steps (for goals longer than an episode).
  hmd_msgs::GoToGoalGoal resetTo(uint64_t seed, bool no_time_limit = false) {
    const hmd_planner::EpisodeSetup setup = scene_->evaluationEpisode("single", seed);
    hmd_msgs::Reset reset;
    reset.request.seed = seed;
    reset.request.start.assign(setup.start.data(), setup.start.data() + 4);
    reset.request.goal = {static_cast<float>(setup.goal.x()), static_cast<float>(setup.goal.y())};
    reset.request.no_time_limit = no_time_limit;
    EXPECT_TRUE(ros::service::call("reset", reset));
    EXPECT_TRUE(reset.response.success) << reset.response.message;
    hmd_msgs::GoToGoalGoal goal;
    goal.goal = reset.request.goal;
    goal.seed = seed;
    goal.level = -1;
    return goal;
  }

  //! Waits until `reached` holds or `seconds` pass, in wall time: in lockstep, simulated time
  //! stands still until someone acts.
  static bool waitUntil(const std::function<bool()>& reached, double seconds) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(seconds);
    while (!reached() && ros::WallTime::now() < deadline) ros::WallDuration(0.01).sleep();
    return reached();
  }

  bool waitDone(double seconds) {
    return waitUntil([this] { return client_.getState().isDone(); }, seconds);
  }

  //! Resets to `seed` and starts a goal of a hundred episodes' steps: lockstep runs an episode in
  //! about half a second, so the goal is still running when the test acts on it, even on a loaded
  //! machine. Returns the goal's step budget once it has stepped 20 times, 0 if it never did.
  uint32_t startLongGoal(uint64_t seed) {
    hmd_msgs::GoToGoalGoal goal = resetTo(seed, /*no_time_limit=*/true);
    goal.max_steps = 100 * episode_steps_;
    long_goal_step_ = 0;
    client_.sendGoal(goal, {}, {}, [this](const hmd_msgs::GoToGoalFeedbackConstPtr& f) {
      long_goal_step_ = f->step;
    });
    return waitUntil([this] { return long_goal_step_.load() >= 20; }, 60.0) ? goal.max_steps : 0;
  }

  //! Sends `goal` and expects the agent to reach it.
  void expectReaches(const hmd_msgs::GoToGoalGoal& goal) {
    client_.sendGoal(goal);
    ASSERT_TRUE(waitDone(120.0));
    EXPECT_EQ(client_.getState(), actionlib::SimpleClientGoalState::SUCCEEDED)
        << client_.getState().getText();
    EXPECT_TRUE(client_.getResult()->success) << client_.getResult()->message;
  }

  ros::NodeHandle nh_;
  Client client_{nh_, "go_to_goal", true};
  std::atomic<uint32_t> long_goal_step_{0};
  std::shared_ptr<const hmd_sim::SceneAdapter> scene_;
  uint32_t episode_steps_ = 0;
};

}  // namespace

TEST_F(GoToGoalTest, ReachesTheGoalFromSeededStartsWithFeedbackEveryStep) {
  for (const uint64_t seed : {0U, 8U}) {
    std::atomic<uint32_t> feedbacks{0};
    std::atomic<uint32_t> last_step{0};
    std::atomic<int> level{0};
    client_.sendGoal(resetTo(seed), {}, {}, [&](const hmd_msgs::GoToGoalFeedbackConstPtr& f) {
      ++feedbacks;
      last_step = f->step;
      level = f->plan_level;
    });
    ASSERT_TRUE(waitDone(120.0)) << "seed " << seed;
    ASSERT_EQ(client_.getState(), actionlib::SimpleClientGoalState::SUCCEEDED)
        << "seed " << seed << ": " << client_.getState().getText();
    const auto result = client_.getResult();
    EXPECT_TRUE(result->success) << "seed " << seed << ": " << result->message;
    EXPECT_EQ(result->steps, episode_steps_);
    EXPECT_LE(result->final_distance, 0.5F) << "seed " << seed;
    EXPECT_GT(result->total_reward, 0.0F) << "seed " << seed;
    // Feedback is published every step, the last one for the episode's last step; it travels on
    // its own topic and may arrive after the result.
    EXPECT_TRUE(waitUntil([&] { return last_step.load() == episode_steps_; }, 10.0))
        << "seed " << seed << ": last feedback step " << last_step.load();
    EXPECT_GE(feedbacks.load(), episode_steps_ / 2) << "seed " << seed;
    EXPECT_GE(level.load(), 1) << "seed " << seed;
  }
}

TEST_F(GoToGoalTest, CancelPreemptsTheRunningGoalAndTheNextGoalIsServed) {
  const uint32_t budget = startLongGoal(8);
  ASSERT_GT(budget, 0U) << "the goal never reached step 20";
  client_.cancelGoal();
  ASSERT_TRUE(waitDone(30.0));
  EXPECT_EQ(client_.getState(), actionlib::SimpleClientGoalState::PREEMPTED)
      << client_.getState().getText();
  EXPECT_LT(client_.getResult()->steps, budget);

  expectReaches(resetTo(0));
}

TEST_F(GoToGoalTest, MalformedGoalIsAbortedNamingTheFieldAndTheServerKeepsServing) {
  hmd_msgs::GoToGoalGoal bad = resetTo(0);
  bad.goal = {1.0F, 2.0F, 3.0F};
  client_.sendGoal(bad);
  ASSERT_TRUE(waitDone(30.0));
  EXPECT_EQ(client_.getState(), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_NE(client_.getResult()->message.find("goal: expected 2 finite values"), std::string::npos)
      << client_.getResult()->message;

  hmd_msgs::GoToGoalGoal short_run = resetTo(0);
  short_run.max_steps = 25;
  client_.sendGoal(short_run);
  ASSERT_TRUE(waitDone(60.0));
  EXPECT_EQ(client_.getState(), actionlib::SimpleClientGoalState::SUCCEEDED)
      << client_.getState().getText();
  EXPECT_EQ(client_.getResult()->steps, 25U);
  EXPECT_FALSE(client_.getResult()->success);
}

TEST_F(GoToGoalTest, ResetDuringAGoalAbortsItNamingTheReset) {
  ASSERT_GT(startLongGoal(8), 0U) << "the goal never reached step 20";
  const hmd_msgs::GoToGoalGoal next = resetTo(0);
  ASSERT_TRUE(waitDone(30.0));
  EXPECT_EQ(client_.getState(), actionlib::SimpleClientGoalState::ABORTED)
      << client_.getState().getText();
  EXPECT_NE(client_.getResult()->message.find("the simulator was reset during the goal"),
            std::string::npos)
      << client_.getResult()->message;

  expectReaches(next);
}

// Run by go_to_goal_replanning.test (controller ~replan_every 5, ~replan_lookahead 12): seeds 4
// and 5 are starts the tiny model's first plan misses open loop (`hmd_eval --planner
// test/models/tiny-umaze-hmd --seeds 20`) but reaches when replans keep its route
// (`--replan-every 5 --replan-lookahead 12`: first arrival 162 and 168).
TEST_F(GoToGoalTest, ReplanningKeepsTheRouteAndReachesGoalsTheFirstPlanMisses) {
  for (const uint64_t seed : {4U, 5U}) {
    std::atomic<uint32_t> replans{0};
    client_.sendGoal(resetTo(seed), {}, {},
                     [&](const hmd_msgs::GoToGoalFeedbackConstPtr& f) { replans = f->replans; });
    ASSERT_TRUE(waitDone(120.0)) << "seed " << seed;
    ASSERT_EQ(client_.getState(), actionlib::SimpleClientGoalState::SUCCEEDED)
        << "seed " << seed << ": " << client_.getState().getText();
    EXPECT_TRUE(client_.getResult()->success)
        << "seed " << seed << ": " << client_.getResult()->message;
    const uint32_t expected_replans = (episode_steps_ - 1) / 5;
    EXPECT_TRUE(waitUntil([&] { return replans.load() >= expected_replans; }, 10.0))
        << "seed " << seed;
    EXPECT_EQ(replans.load(), expected_replans) << "seed " << seed;
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_go_to_goal");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
