// The scene adapters: what the planner and evaluation ask of each family.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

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
  // A jump whose ends and midpoint are free still crosses a wall: medium's row 2 is "#OO#OOO#".
  const auto medium = hmd_sim::makeSceneAdapter("maze2d-medium");
  EXPECT_DOUBLE_EQ(medium->planFeasibility(rows({{2, 2, 0, 0}, {2, 6, 0, 0}})), 0.0);
  EXPECT_DOUBLE_EQ(medium->planFeasibility(rows({{2, 4, 0, 0}, {2, 6, 0, 0}})), 1.0);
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

  // The state box: the joints' ranges and the velocity clip, the height and pitch unbounded.
  const hmd_sim::Bounds box = hopper->stateBox();
  ASSERT_EQ(box.low.size(), 11);
  ASSERT_EQ(box.high.size(), 11);
  EXPECT_TRUE(std::isinf(box.low[0]) && std::isinf(box.high[0]));
  EXPECT_TRUE(std::isinf(box.low[1]) && std::isinf(box.high[1]));
  EXPECT_NEAR(box.low[2], -150.0 * M_PI / 180.0, 1e-6);  // thigh
  EXPECT_DOUBLE_EQ(box.high[2], 0.0);
  for (int d = 5; d < 11; ++d) {
    EXPECT_DOUBLE_EQ(box.low[d], -10.0);
    EXPECT_DOUBLE_EQ(box.high[d], 10.0);
  }
  // A state projected onto it fits, however far out it was.
  Eigen::VectorXd wild = ok;
  wild[2] = 1.0;
  wild[3] = -3.0;
  wild[7] = -40.0;
  EXPECT_FALSE(hopper->stateFits(wild));
  EXPECT_TRUE(hopper->stateFits(wild.cwiseMax(box.low).cwiseMin(box.high)));

  const auto maze = hmd_sim::makeSceneAdapter("maze2d-umaze");
  const hmd_sim::Bounds free = maze->stateBox();  // walls are no box
  ASSERT_EQ(free.low.size(), 4);
  EXPECT_TRUE(free.low.array().isInf().all() && free.high.array().isInf().all());
}

namespace {

hmd_sim::TrajectoryRecord mazePath(std::initializer_list<std::pair<float, float>> xy,
                                   std::vector<float> goal) {
  hmd_sim::TrajectoryRecord r;
  r.scene = "maze2d-umaze";
  r.obs_dim = 4;
  r.action_dim = 2;
  r.goal = std::move(goal);
  for (const auto& [x, y] : xy) {
    r.observations.insert(r.observations.end(), {x, y, 0.0F, 0.0F});
    r.actions.insert(r.actions.end(), {0.0F, 0.0F});
    r.rewards.push_back(-1.0F);
  }
  return r;
}

std::string temporaryPng(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("hmd_adapter_" + name + ".png")).string();
}

}  // namespace

TEST(Maze2dAdapter, GivesTheDataHooksMaze2dsTerms) {
  const auto maze = hmd_sim::makeSceneAdapter("maze2d-umaze");
  EXPECT_DOUBLE_EQ(maze->controlPeriod(), maze->makeEnv()->dt());
  // One step moves at most sqrt(2) x 5 m/s x 0.01 s; the join allows half a step more.
  EXPECT_NEAR(maze->continuationGap(), 1.5 * std::sqrt(2.0) * 0.05, 1e-12);
  EXPECT_EQ(maze->reachDims(), (std::vector<int>{0, 1}));
  EXPECT_EQ(maze->velocityOfPosition(), (std::vector<std::pair<int, int>>{{0, 2}, {1, 3}}));

  // The sparse reward: 1 within 0.5 of the goal (1, 1).
  auto path = mazePath({{3.0F, 1.0F}, {1.6F, 1.0F}, {1.4F, 1.0F}}, {1.0F, 1.0F});
  ASSERT_TRUE(maze->labelRewardsFromStates(path));
  EXPECT_EQ(path.rewards, (std::vector<float>{0.0F, 0.0F, 1.0F}));
  auto no_goal = mazePath({{1.0F, 1.0F}}, {});
  EXPECT_THROW(maze->labelRewardsFromStates(no_goal), std::invalid_argument);

  // Coverage: the path visits the free cells (3, 1) and (1, 1) in that order ((2, 1) is a wall):
  // one ordered pair of umaze's 7 x 6.
  auto coverage = maze->makeDatasetCoverage();
  ASSERT_NE(coverage, nullptr);
  const auto count = coverage->of({path});
  EXPECT_EQ(count.covered, 1);
  EXPECT_EQ(count.total, 42);
  EXPECT_DOUBLE_EQ(coverage->add({path}), count.share());
  EXPECT_NE(maze->describeDataset({path}).find("ordered cell pairs"), std::string::npos);

  const auto trace = maze->tracePath(path);
  ASSERT_EQ(trace.size(), 3U);
  EXPECT_DOUBLE_EQ(trace[1].x(), 1.6F);
  EXPECT_DOUBLE_EQ(trace[1].y(), 1.0);
  EXPECT_EQ(maze->planAnchorBody(), "");
  const auto plan_points = maze->planPoints(rows({{3.0, 1.0, 0.0, 0.0}, {1.6, 1.0, 0.0, 0.0}}), 5,
                                            Eigen::Vector3d::Ones());
  ASSERT_EQ(plan_points.size(), 2U);
  EXPECT_EQ(plan_points[1], Eigen::Vector3d(1.6, 1.0, 0.05));
  EXPECT_THROW(maze->planPoints(Eigen::MatrixXd::Zero(2, 1), 1, Eigen::Vector3d::Zero()),
               std::invalid_argument);

  // Pictures are written through the adapter.
  const std::string dataset_png = temporaryPng("maze_dataset");
  hmd_sim::DatasetPicture picture;
  picture.title = "umaze";
  maze->plotDataset({path}, picture, dataset_png);
  picture.coverage_map = true;
  maze->plotDataset({path}, picture, dataset_png);
  EXPECT_GT(std::filesystem::file_size(dataset_png), 1000U);
  hmd_sim::EpisodePicture episode;
  episode.executed = rows({{3.0, 1.0, 0.0, 0.0}, {2.0, 1.0, 0.0, 0.0}});
  episode.plan.push_back({1, episode.executed});
  episode.goal = Eigen::Vector2d(1.0, 1.0);
  const std::string episode_png = temporaryPng("maze_episode");
  maze->plotEpisode(episode, episode_png);
  EXPECT_GT(std::filesystem::file_size(episode_png), 1000U);
  std::filesystem::remove(dataset_png);
  std::filesystem::remove(episode_png);

  // Scripted demonstrations: the expert's streams, the same for a seed.
  const auto demos = maze->collectDemonstrations(600, 3, 2);
  int64_t steps = 0;
  for (const auto& d : demos) steps += d.length();
  EXPECT_GE(steps, 600);
  EXPECT_EQ(demos, maze->collectDemonstrations(600, 3, 1));
}

TEST(LocomotionAdapter, LeavesRewardsToAHeadAndDrawsFromFullStates) {
  const auto hopper = hmd_sim::makeSceneAdapter("hopper");
  EXPECT_DOUBLE_EQ(hopper->controlPeriod(), 0.008);
  EXPECT_EQ(hopper->continuationGap(), 0.0);
  EXPECT_EQ(hopper->reachDims().size(), 11U);
  EXPECT_TRUE(hopper->velocityOfPosition().empty());
  EXPECT_EQ(hopper->makeDatasetCoverage(), nullptr);
  EXPECT_THROW(hopper->collectDemonstrations(100, 0, 1), std::invalid_argument);

  // An episode of random actions with the full states recorded, as make collect writes them.
  auto env = hopper->makeEnv();
  hmd_sim::TrajectoryRecord episode;
  episode.scene = "hopper";
  episode.obs_dim = env->obsDim();
  episode.action_dim = env->actionDim();
  episode.state_dim = env->stateDim();
  episode.source = hmd_sim::TrajectorySource::kEpisode;
  Eigen::VectorXd obs = env->reset(hmd_sim::ResetRequest{1, std::nullopt, std::nullopt});
  Eigen::MatrixXd executed(20, env->obsDim());
  for (int t = 0; t < 20; ++t) {
    executed.row(t) = obs.transpose();
    const Eigen::VectorXd state = env->state();
    for (int i = 0; i < obs.size(); ++i) episode.observations.push_back(static_cast<float>(obs[i]));
    for (int i = 0; i < state.size(); ++i) episode.states.push_back(static_cast<float>(state[i]));
    const Eigen::VectorXd action = Eigen::VectorXd::Constant(env->actionDim(), 0.1);
    for (int i = 0; i < action.size(); ++i) episode.actions.push_back(0.1F);
    const auto step = env->step(action);
    episode.rewards.push_back(static_cast<float>(step.reward));
    obs = step.observation;
  }
  hmd_sim::TrajectoryRecord copy = episode;
  EXPECT_FALSE(hopper->labelRewardsFromStates(copy));
  EXPECT_EQ(copy, episode);
  EXPECT_NE(hopper->describeDataset({episode}).find("return"), std::string::npos);

  const auto trace = hopper->tracePath(episode);
  ASSERT_EQ(trace.size(), 20U);
  EXPECT_DOUBLE_EQ(trace[0].x(), episode.states[0]);  // x
  EXPECT_DOUBLE_EQ(trace[0].z(), episode.states[1]);  // torso height
  hmd_sim::TrajectoryRecord observations_only = episode;
  observations_only.state_dim = 0;
  observations_only.states.clear();
  EXPECT_THROW(hopper->tracePath(observations_only), std::invalid_argument);

  // A plan's observations leave x out: the torso's x is dead-reckoned from the anchor's by the
  // planned x velocity, within a few millimetres of where the simulator put it over 20 steps,
  // and every second state of the same plan at stride 2 lands near the same places.
  EXPECT_EQ(hopper->planAnchorBody(), "torso");
  const Eigen::Vector3d origin(episode.states[0], 0.0, 0.0);
  const auto planned = hopper->planPoints(executed, 1, origin);
  ASSERT_EQ(planned.size(), 20U);
  double far = 0.0;
  for (size_t t = 0; t < planned.size(); ++t) {
    far = std::max(far, std::abs(planned[t].x() - trace[t].x()));
    EXPECT_DOUBLE_EQ(planned[t].z(), executed(static_cast<Eigen::Index>(t), 0));
  }
  EXPECT_GT(std::abs(trace.back().x() - trace.front().x()), 0.002);  // it moved
  EXPECT_LT(far, 0.01);
  Eigen::MatrixXd every_second(10, executed.cols());
  for (int k = 0; k < 10; ++k) every_second.row(k) = executed.row(Eigen::Index{2} * k);
  const auto coarse = hopper->planPoints(every_second, 2, origin);
  EXPECT_LT(std::abs(coarse.back().x() - trace[18].x()), 0.02);
  EXPECT_THROW(hopper->planPoints(executed.leftCols(5), 1, origin), std::invalid_argument);

  const std::string dataset_png = temporaryPng("hopper_dataset");
  hopper->plotDataset({episode}, hmd_sim::DatasetPicture{}, dataset_png);
  EXPECT_GT(std::filesystem::file_size(dataset_png), 1000U);
  hmd_sim::EpisodePicture picture;
  picture.executed = executed;
  picture.plan.push_back({1, executed});
  picture.title = "hopper";
  const std::string episode_png = temporaryPng("hopper_episode");
  hopper->plotEpisode(picture, episode_png);
  EXPECT_GT(std::filesystem::file_size(episode_png), 1000U);
  std::filesystem::remove(dataset_png);
  std::filesystem::remove(episode_png);
}
