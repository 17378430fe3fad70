#include <gtest/gtest.h>
#include <hmd_msgs/GetPlan.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <thread>

namespace {

hmd_msgs::GetPlan request(std::vector<float> start, std::vector<float> goal, int level = -1) {
  hmd_msgs::GetPlan srv;
  srv.request.start = std::move(start);
  srv.request.goal = std::move(goal);
  srv.request.level = level;
  srv.request.seed = 1;
  return srv;
}

class PlannerNodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ros::service::waitForService("get_plan", ros::Duration(60)));
    client_ = nh_.serviceClient<hmd_msgs::GetPlan>("get_plan");
  }

  std::string refusal(hmd_msgs::GetPlan srv) {
    EXPECT_TRUE(client_.call(srv));
    EXPECT_FALSE(srv.response.success);
    return srv.response.message;
  }

  ros::NodeHandle nh_;
  ros::ServiceClient client_;
};

}  // namespace

TEST_F(PlannerNodeTest, RoundTripReturnsEveryLevelAndTheDensePlan) {
  visualization_msgs::MarkerArray markers;
  std::atomic<bool> got_markers{false};
  ros::Subscriber sub = nh_.subscribe<visualization_msgs::MarkerArray>(
      "plan_levels", 1, [&](const visualization_msgs::MarkerArray::ConstPtr& m) {
        markers = *m;
        got_markers = true;
      });
  auto srv = request({3.0F, 1.0F, 0.0F, 0.0F}, {1.0F, 1.0F}, 3);
  ASSERT_TRUE(client_.call(srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  const auto& plan = srv.response.plan;
  EXPECT_EQ(plan.planner, "hmd");
  EXPECT_EQ(plan.scene, "maze2d-umaze");
  ASSERT_EQ(plan.levels.size(), 3U);
  EXPECT_EQ(plan.levels[0].level, 3U);
  EXPECT_EQ(plan.levels[2].level, 1U);
  EXPECT_EQ(plan.dense_length, 25U);
  EXPECT_EQ(plan.dense_states.size(), 25U * plan.state_dim);
  EXPECT_EQ(plan.actions.size(), 24U * plan.action_dim);
  EXPECT_NEAR(plan.dense_states[0], 3.0, 1e-4);
  EXPECT_NEAR(plan.dense_states[1], 1.0, 1e-4);
  EXPECT_GT(plan.planning_time, 0.0);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(5.0);
  while (!got_markers && ros::WallTime::now() < deadline) ros::WallDuration(0.05).sleep();
  ASSERT_TRUE(got_markers);
  EXPECT_EQ(markers.markers.front().action, visualization_msgs::Marker::DELETEALL);
  std::set<std::string> namespaces;
  for (const auto& m : markers.markers) {
    if (!m.ns.empty()) namespaces.insert(m.ns);
  }
  EXPECT_EQ(namespaces, (std::set<std::string>{"level_1", "level_2", "level_3"}));
}

TEST_F(PlannerNodeTest, BudgetSizesThePlanAndReplanningModeRefinesTheFirstWindow) {
  auto srv = request({3.0F, 1.0F, 0.0F, 0.0F}, {1.0F, 1.0F});
  srv.request.budget_steps = 10;  // level 2 (span 12 of the tiny model), ceil(10 / 2) = 5
  ASSERT_TRUE(client_.call(srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  ASSERT_EQ(srv.response.plan.levels.size(), 2U);
  EXPECT_EQ(srv.response.plan.levels.front().level, 2U);
  EXPECT_EQ(srv.response.plan.dense_length, 11U);
  const auto& dense = srv.response.plan.dense_states;
  const size_t last = size_t{10} * srv.response.plan.state_dim;
  EXPECT_NEAR(dense[last], 1.0, 1e-4);
  EXPECT_NEAR(dense[last + 1], 1.0, 1e-4);

  auto replan = request({3.0F, 1.0F, 0.0F, 0.0F}, {1.0F, 1.0F}, 3);
  replan.request.first_segment_only = true;  // 3 of 6 parent segments per level: 7 states
  ASSERT_TRUE(client_.call(replan));
  ASSERT_TRUE(replan.response.success) << replan.response.message;
  EXPECT_EQ(replan.response.plan.dense_length, 7U);
  EXPECT_NEAR(replan.response.plan.dense_states[0], 3.0, 1e-4);
}

// A replan warm-started from the plan being followed: the same request gives the same plan, a
// warm start without a plan or with a plan whose arrays disagree with their dims is refused by
// name, and the node keeps serving.
TEST_F(PlannerNodeTest, AWarmStartReplansFromThePlanItIsGiven) {
  auto first = request({3.0F, 1.0F, 0.0F, 0.0F}, {1.0F, 1.0F}, 3);
  ASSERT_TRUE(client_.call(first));
  ASSERT_TRUE(first.response.success) << first.response.message;
  auto warm = request({3.0F, 1.0F, 0.0F, 0.0F}, {1.0F, 1.0F}, 3);
  warm.request.first_segment_only = true;
  warm.request.warm_start_noise = 0.5F;
  warm.request.warm_start_plan = first.response.plan;
  warm.request.warm_start_steps_executed = 2;
  auto again = warm;
  ASSERT_TRUE(client_.call(warm));
  ASSERT_TRUE(warm.response.success) << warm.response.message;
  ASSERT_TRUE(client_.call(again));
  EXPECT_EQ(warm.response.plan.dense_states, again.response.plan.dense_states);
  EXPECT_NEAR(warm.response.plan.dense_states[0], 3.0, 1e-4);

  auto no_plan = warm;
  no_plan.request.warm_start_plan = hmd_msgs::Plan();
  EXPECT_NE(refusal(no_plan).find("warm_start.levels"), std::string::npos);
  auto short_level = warm;
  short_level.request.warm_start_plan.levels[0].states.pop_back();
  EXPECT_NE(refusal(short_level).find("warm_start_plan.levels[0].states"), std::string::npos);
  auto too_noisy = warm;
  too_noisy.request.warm_start_noise = 2.0F;
  EXPECT_NE(refusal(too_noisy).find("warm_start.noise"), std::string::npos);
  ASSERT_TRUE(client_.call(first));
  EXPECT_TRUE(first.response.success) << first.response.message;
}

TEST_F(PlannerNodeTest, EveryBadRequestIsRefusedWithItsReason) {
  EXPECT_NE(refusal(request({3.0F, 1.0F}, {1.0F, 1.0F})).find("start: expected 4 values"),
            std::string::npos);
  EXPECT_NE(refusal(request({3.0F, 1.0F, 0.0F, 0.0F}, {1.0F})).find("goal: expected 2"),
            std::string::npos);
  EXPECT_NE(refusal(request({NAN, 1.0F, 0.0F, 0.0F}, {1.0F, 1.0F})).find("not finite"),
            std::string::npos);
  EXPECT_NE(refusal(request({3.0F, 1.0F, 0.0F, 0.0F}, {1.0F, INFINITY})).find("not finite"),
            std::string::npos);
  EXPECT_NE(refusal(request({0.0F, 0.0F, 0.0F, 0.0F}, {1.0F, 1.0F})).find("wall cell (0, 0)"),
            std::string::npos);
  EXPECT_NE(refusal(request({3.0F, 1.0F, 0.0F, 0.0F}, {2.0F, 2.0F})).find("wall cell (2, 2)"),
            std::string::npos);
  EXPECT_NE(refusal(request({3.0F, 1.0F, 0.0F, 0.0F}, {40.0F, 1.0F})).find("off the map"),
            std::string::npos);
  EXPECT_NE(refusal(request({3.0F, 1.0F, 0.0F, 0.0F}, {1.0F, 1.0F}, 7)).find("level: 7"),
            std::string::npos);
  auto too_long = request({3.0F, 1.0F, 0.0F, 0.0F}, {1.0F, 1.0F});
  too_long.request.budget_steps = 4000000000U;  // beyond int32: must not wrap to a negative
  ASSERT_TRUE(client_.call(too_long));
  EXPECT_TRUE(too_long.response.success) << too_long.response.message;  // the full top window
  EXPECT_EQ(too_long.response.plan.dense_length, 25U);
  auto bad_sampler = request({3.0F, 1.0F, 0.0F, 0.0F}, {1.0F, 1.0F});
  bad_sampler.request.sampler = "euler";
  EXPECT_NE(refusal(bad_sampler).find("sampler"), std::string::npos);
  auto maximise = request({3.0F, 1.0F, 0.0F, 0.0F}, {1.0F, 1.0F});
  maximise.request.objective = "return";
  EXPECT_NE(refusal(maximise).find("objective: 'return'"), std::string::npos);
  auto alive = request({3.0F, 1.0F, 0.0F, 0.0F}, {1.0F, 1.0F});
  ASSERT_TRUE(client_.call(alive));
  EXPECT_TRUE(alive.response.success) << alive.response.message;
}

TEST_F(PlannerNodeTest, ConcurrentClientsAreAllAnswered) {
  constexpr int kClients = 6;
  std::atomic<int> answered{0};
  std::vector<std::thread> clients;
  clients.reserve(kClients);
  for (int i = 0; i < kClients; ++i) {
    clients.emplace_back([&, i] {
      ros::ServiceClient client = nh_.serviceClient<hmd_msgs::GetPlan>("get_plan");
      auto srv = request({3.0F, 1.0F, 0.0F, 0.0F}, {1.0F, 1.0F});
      srv.request.seed = static_cast<uint64_t>(i);
      if (client.call(srv) && srv.response.success) ++answered;
    });
  }
  for (auto& c : clients) c.join();
  EXPECT_EQ(answered.load(), kClients);
}

TEST(PlannerNodeStartup, MissingModelExitsNamingTheFile) {
  const std::string command =
      std::string(PLANNER_NODE_BIN) + " __name:=bad_planner _model_dir:=/nonexistent/model 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[512];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) output += buffer;
  const int status = pclose(pipe);
  EXPECT_NE(WEXITSTATUS(status), 0);
  EXPECT_NE(output.find("/nonexistent/model/planner.yaml"), std::string::npos) << output;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_planner_node");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  ros::shutdown();
  return result;
}
