// The scene adapters: what the planner and evaluation ask of each family.
#include <gtest/gtest.h>

#include "hmd_sim/scene_registry.h"

namespace {

Eigen::MatrixXd rows(std::initializer_list<std::initializer_list<double>> values) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(values.size()),
                    static_cast<Eigen::Index>(values.begin()->size()));
  Eigen::Index r = 0;
  for (const auto& row : values) {
    Eigen::Index c = 0;
    for (double v : row) m(r, c++) = v;
    ++r;
  }
  return m;
}

}  // namespace

TEST(Maze2dAdapter, ChecksWallsRanksByClearanceAndLengthAndSetsUpEpisodes) {
  const auto maze = hmd_sim::makeSceneAdapter("maze2d-umaze");
  EXPECT_EQ(maze->family(), "maze2d");
  EXPECT_TRUE(maze->hasGoal());
  EXPECT_EQ(maze->evaluationTasks(), (std::vector<std::string>{"single", "multi"}));
  // umaze: row 1 is "#GOO#", row 2 "###O#", row 3 "#OOO#".
  EXPECT_NO_THROW(maze->requireValidStart(Eigen::Vector4d(1.0, 1.0, 0.0, 0.0), "start"));
  EXPECT_THROW(maze->requireValidStart(Eigen::Vector4d(0.0, 0.0, 0.0, 0.0), "start"),
               std::invalid_argument);
  EXPECT_THROW(maze->requireValidGoal(Eigen::Vector2d(2.0, 1.0), "goal"), std::invalid_argument);
  const Eigen::MatrixXd clear = rows({{1, 1, 0, 0}, {1, 2, 0, 0}, {1, 3, 0, 0}});
  const Eigen::MatrixXd through_wall = rows({{1, 1, 0, 0}, {2, 1, 0, 0}, {3, 1, 0, 0}});
  EXPECT_DOUBLE_EQ(maze->planFeasibility(clear), 1.0);
  EXPECT_DOUBLE_EQ(maze->planFeasibility(through_wall), 0.0);
  EXPECT_DOUBLE_EQ(maze->planCost(clear), 2.0);
  EXPECT_TRUE(maze->stateFits(Eigen::Vector4d(1.0, 1.0, 0.0, 0.0)));
  EXPECT_FALSE(maze->stateFits(Eigen::Vector4d(2.0, 1.0, 0.0, 0.0)));
  const hmd_sim::EpisodeSetup single = maze->evaluationEpisode("single", 3);
  EXPECT_EQ(single.goal, Eigen::Vector2d(1.0, 1.0));  // the 'G' cell
  EXPECT_EQ(single.start, maze->evaluationEpisode("multi", 3).start);
  EXPECT_THROW(maze->evaluationEpisode("return", 3), std::invalid_argument);
  EXPECT_EQ(maze->makeEnv()->name(), "maze2d-umaze");
}

TEST(LocomotionAdapter, HasNoGoalAndJudgesPlansByJointLimitsAndVelocityClip) {
  const auto hopper = hmd_sim::makeSceneAdapter("hopper");
  EXPECT_EQ(hopper->family(), "locomotion");
  EXPECT_FALSE(hopper->hasGoal());
  EXPECT_DOUBLE_EQ(hopper->referenceScores().max, 3234.3);
  try {
    hopper->requireValidGoal(Eigen::Vector2d(1.0, 1.0), "goal");
    FAIL() << "a goal was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("has no goal"), std::string::npos) << e.what();
  }
  const hmd_sim::EpisodeSetup setup = hopper->evaluationEpisode("return", 5);
  ASSERT_EQ(setup.start.size(), 11);
  EXPECT_EQ(setup.goal.size(), 0);
  EXPECT_NEAR(setup.start[0], 1.25, 0.006);
  EXPECT_THROW(hopper->evaluationEpisode("single", 5), std::invalid_argument);
  // Observation: z, pitch, thigh, leg, foot, then 6 velocities. Thigh range is -150..0 deg.
  Eigen::VectorXd ok = setup.start;
  EXPECT_TRUE(hopper->stateFits(ok));
  Eigen::VectorXd bent = ok;
  bent[2] = 0.3;  // thigh beyond 0 by more than the soft-limit tolerance
  EXPECT_FALSE(hopper->stateFits(bent));
  bent[2] = 0.03;  // within the tolerance
  EXPECT_TRUE(hopper->stateFits(bent));
  Eigen::VectorXd fast = ok;
  fast[7] = 10.5;  // beyond the observation's clip
  EXPECT_FALSE(hopper->stateFits(fast));
  Eigen::MatrixXd plan(4, 11);
  plan.row(0) = ok.transpose();
  plan.row(1) = ok.transpose();
  plan.row(2) = fast.transpose();
  plan.row(3) = ok.transpose();
  EXPECT_DOUBLE_EQ(hopper->planFeasibility(plan), 0.75);
}
