#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "hmd_planner/control/closed_loop.h"
#include "hmd_planner/evaluation/evaluation.h"
#include "hmd_planner/planning/model_files.h"
#include "hmd_planner/planning/recursive_planner.h"
#include "hmd_planner/planning/route_keeper.h"
#include "hmd_planner/training/trainer.h"
#include "hmd_sim/scene_registry.h"

namespace fs = std::filesystem;
using namespace hmd_planner;

namespace {

// Tiny models on maze2d-umaze: HMD with strides (1, 2, 4), 8-state windows and 6 top
// intervals; HD with jump 4; a flat Diffuser over 24 steps. Trained for a few steps only:
// these tests check structure, not plan quality.
class PlannerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    torch::set_num_threads(2);
    root_ = fs::temp_directory_path() / ("hmd_planner_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    const TrajectoryDataset data(
        hmd_sim::makeSceneAdapter("maze2d-umaze")->collectDemonstrations(6000, 0, 2),
        Normalizer::Kind::kLimits);
    const UNetConfig hmd_unet{4, 16, {1, 2}, 5, 3};
    const DiffusionConfig diffusion{10, false, true, 0, 1.0};
    train(data,
          std::make_unique<DiffusionObjective>(
              data, hmd_unet, diffusion,
              std::vector<LevelWindow>{{1, {8, 1, false}, {{0, 6}, {0, 2, 4, 6}}},
                                       {2, {8, 2, false}, {{0, 6}, {0, 2, 4, 6}}},
                                       {3, {8, 4, false}, {{0, 6}}}},
              ConditionMode::kStartGoal, 0),
          "hmd/diffusion", 20);
    depth_ = std::make_unique<DepthObjective>(data, std::vector<int>{6, 12, 24},
                                              std::vector<int>{64, 64}, 0);
    train(data, nullptr, "hmd/depth", 600, depth_.get());
    train(data,
          std::make_unique<HeadObjective>(data, HeadObjective::Head::kInverseDynamics,
                                          std::vector<int>{32}, 0),
          "hmd/inverse_dynamics", 20);
    write(root_ / "hmd" / "planner.yaml",
          "format: hmd_planner/1\nkind: hmd\nscene: maze2d-umaze\ndiffusion: diffusion\n"
          "depth: depth\ninverse_dynamics: inverse_dynamics\nstrides: [1, 2, 4]\n"
          "top_intervals: 6\nwindow: 8\nsampler: ddim\nsteps: 5\n");
    const UNetConfig flat{4, 16, {1, 2}, 5, 0};
    train(data,
          std::make_unique<DiffusionObjective>(
              data, flat, diffusion, std::vector<LevelWindow>{{0, {8, 4, false}, {{0, 6}}}},
              ConditionMode::kStartGoal, 0),
          "hd/high", 20);
    train(data,
          std::make_unique<DiffusionObjective>(
              data, flat, diffusion, std::vector<LevelWindow>{{0, {6, 1, false}, {{0, 4}}}},
              ConditionMode::kStartGoal, 0),
          "hd/low", 20);
    write(root_ / "hd" / "planner.yaml",
          "format: hmd_planner/1\nkind: hd\nscene: maze2d-umaze\nhigh: high\nlow: low\njump: 4\n"
          "top_intervals: 6\nsampler: ddim\nsteps: 5\n");
    train(data,
          std::make_unique<DiffusionObjective>(
              data, UNetConfig{6, 16, {1, 2}, 5, 0}, DiffusionConfig{10, false, true, 2, 1.0},
              std::vector<LevelWindow>{{0, {24, 1, true}, {}}}, ConditionMode::kStartGoal, 0),
          "diffuser/diffusion", 20);
    write(root_ / "diffuser" / "planner.yaml",
          "format: hmd_planner/1\nkind: diffuser\nscene: maze2d-umaze\ndiffusion: diffusion\n"
          "sampler: ddpm\n");
  }
  static void TearDownTestSuite() {
    depth_.reset();
    fs::remove_all(root_);
  }

  static void train(const TrajectoryDataset& data, std::unique_ptr<TrainingObjective> owned,
                    const std::string& out, int64_t steps, TrainingObjective* borrowed = nullptr) {
    TrainingObjective& objective = borrowed != nullptr ? *borrowed : *owned;
    TrainerConfig config;
    config.steps = steps;
    config.batch = 32;
    config.learning_rate = 2e-3;
    config.log_every = steps;
    config.checkpoint_every = steps;
    Trainer(objective, data.normalizer(), config, {"maze2d-umaze", 4, 2, {"memory"}, "test"},
            (root_ / out).string())
        .run(false);
  }
  static void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }
  // A copy of the tiny HMD planner under `name` whose planner.yaml adds the `extra` lines.
  static std::unique_ptr<Planner> hmdWithLayout(const std::string& name, const std::string& extra) {
    const fs::path dir = root_ / name;
    fs::remove_all(dir);
    fs::copy(root_ / "hmd", dir, fs::copy_options::recursive);
    write(dir / "planner.yaml",
          "format: hmd_planner/1\nkind: hmd\nscene: maze2d-umaze\ndiffusion: diffusion\n"
          "depth: depth\ninverse_dynamics: inverse_dynamics\nstrides: [1, 2, 4]\n"
          "top_intervals: 6\nwindow: 8\nsampler: ddim\nsteps: 5\n" +
              extra);
    return loadPlanner(dir.string());
  }

  static PlanRequest request(const Eigen::Vector4d& start, const Eigen::Vector2d& goal) {
    PlanRequest r;
    r.start = start;
    r.goal = goal;
    r.seed = 3;
    return r;
  }

  // Begins `loop` on the episode's start and goal (seed 7) and runs its first `steps` steps.
  static void runEpisodeStart(ClosedLoop& loop, const Planner& planner,
                              const hmd_sim::EpisodeSetup& setup, int steps) {
    PlanRequest first;
    first.start = setup.start;
    first.goal = setup.goal;
    first.seed = 7;
    loop.begin(first);
    const auto env = planner.scene().makeEnv();
    env->reset(hmd_sim::ResetRequest{1, setup.start, setup.goal});
    for (int t = 0; t < steps; ++t) env->step(loop.act(env->observation()));
  }

  static fs::path root_;
  static std::unique_ptr<DepthObjective> depth_;
};
fs::path PlannerTest::root_;
std::unique_ptr<DepthObjective> PlannerTest::depth_;

constexpr double kExact = 1e-5;  // normalise -> unnormalise round trip of float32

}  // namespace

TEST_F(PlannerTest, HmdLevelsRefineExactlyOnTheirParentSubgoals) {
  auto planner = loadPlanner((root_ / "hmd").string());
  ASSERT_EQ(planner->kind(), "hmd");
  auto r = request({3.0, 1.0, 0.0, 0.0}, {1.0, 1.0});
  r.level = 3;
  const PlanResult plan = planner->plan(r);
  ASSERT_EQ(plan.levels.size(), 3U);
  const std::vector<int> strides{4, 2, 1};
  const std::vector<Eigen::Index> rows{7, 13, 25};
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(plan.levels[i].level, 3 - static_cast<int>(i));
    EXPECT_EQ(plan.levels[i].stride, strides[i]);
    EXPECT_EQ(plan.levels[i].states.rows(), rows[i]);
  }
  EXPECT_LT((plan.levels[0].states.row(0).transpose() - r.start).norm(), kExact);
  EXPECT_LT((plan.levels[0].states.row(6).head<2>().transpose() - r.goal).norm(), kExact);
  EXPECT_LT(plan.levels[0].states.row(6).tail<2>().norm(), kExact);
  for (size_t i = 1; i < 3; ++i) {
    const auto& parent = plan.levels[i - 1].states;
    const auto& child = plan.levels[i].states;
    for (Eigen::Index k = 0; k < parent.rows(); ++k) {
      EXPECT_LT((child.row(2 * k) - parent.row(k)).norm(), kExact) << "level " << i << " k " << k;
    }
  }
  EXPECT_EQ(plan.dense.rows(), 25);
  EXPECT_EQ(plan.actions.rows(), 24);
  EXPECT_EQ(plan.actions.cols(), 2);
  EXPECT_GE(plan.feasibility, 0.0);
}

TEST_F(PlannerTest, ReplanningRefinesOnlyTheFirstWindow) {
  auto planner = loadPlanner((root_ / "hmd").string());
  auto r = request({3.0, 1.0, 0.0, 0.0}, {1.0, 1.0});
  r.level = 3;
  r.first_segment_only = true;
  const PlanResult plan = planner->plan(r);
  // Level 2 refines the first 3 of 6 parent segments (7 states), level 1 the first 3 of those.
  EXPECT_EQ(plan.levels[1].states.rows(), 7);
  EXPECT_EQ(plan.dense.rows(), 7);
  EXPECT_LT((plan.dense.row(0).transpose() - r.start).norm(), kExact);
}

TEST_F(PlannerTest, ABudgetSizesTheTopPlanAndPicksTheLowestLevelThatSpansIt) {
  LevelLayout layout;
  layout.strides = {1, 2, 4};
  layout.top_intervals = 6;
  layout.window = 8;
  EXPECT_EQ(layout.levelFor(5), 1);
  EXPECT_EQ(layout.levelFor(6), 1);
  EXPECT_EQ(layout.levelFor(7), 2);
  EXPECT_EQ(layout.levelFor(24), 3);
  EXPECT_EQ(layout.levelFor(100), 3);
  EXPECT_EQ(layout.intervalsFor(3, 9), 3);    // ceil(9 / 4)
  EXPECT_EQ(layout.intervalsFor(3, 100), 6);  // at most top_intervals
  EXPECT_EQ(layout.intervalsFor(3, std::numeric_limits<int>::max()), 6);
  EXPECT_EQ(layout.intervalsFor(2, 1), 1);
  auto planner = loadPlanner((root_ / "hmd").string());
  ASSERT_TRUE(planner->sizesPlan());
  auto r = request({3.0, 1.0, 0.0, 0.0}, {1.0, 1.0});
  r.budget_steps = 10;  // level 2 (span 12), ceil(10 / 2) = 5 intervals
  const PlanResult plan = planner->plan(r);
  EXPECT_EQ(plan.start_level, 2);
  ASSERT_EQ(plan.levels.front().states.rows(), 6);
  EXPECT_EQ(plan.dense.rows(), 11);
  EXPECT_LT((plan.dense.row(0).transpose() - r.start).norm(), kExact);
  EXPECT_LT((plan.dense.row(10).head<2>().transpose() - r.goal).norm(), kExact);
  for (Eigen::Index k = 0; k < 6; ++k) {
    EXPECT_LT((plan.dense.row(2 * k) - plan.levels.front().states.row(k)).norm(), kExact) << k;
  }
  r.level = 3;  // a forced level keeps the level and sizes its window: ceil(10 / 4) = 3
  EXPECT_EQ(planner->plan(r).dense.rows(), 13);
}

TEST_F(PlannerTest, SeveralGoalSpansKeepTheShortestPlanAsFeasibleAsTheBest) {
  const auto spans = [](const std::string& extra) {
    return hmdWithLayout("spans" + std::to_string(std::hash<std::string>{}(extra)), extra);
  };
  auto r = request({3.0, 1.0, 0.0, 0.0}, {1.0, 1.0});
  r.level = 3;  // stride 4: 3 intervals are 13 dense states, 6 are 25
  // Any slack: the shortest span.
  const PlanResult shortest = spans("goal_intervals: [3, 6]\ngoal_interval_slack: 1.0\n")->plan(r);
  ASSERT_EQ(shortest.dense.rows(), 13);
  EXPECT_LT((shortest.dense.row(12).head<2>().transpose() - r.goal).norm(), kExact);
  // No slack: the 3-interval plan (sampled first, so the same as a planner of that span alone)
  // unless the 6-interval one is more feasible.
  auto planner = spans("goal_intervals: [3, 6]\n");
  const PlanResult kept = planner->plan(r);
  const PlanResult first = spans("goal_intervals: [3]\n")->plan(r);
  ASSERT_EQ(first.dense.rows(), 13);
  const double first_feasible = planner->scene().planFeasibility(first.dense);
  if (kept.dense.rows() == 13) {
    EXPECT_LT((kept.dense - first.dense).norm(), kExact);
  } else {
    ASSERT_EQ(kept.dense.rows(), 25);
    EXPECT_GT(planner->scene().planFeasibility(kept.dense), first_feasible);
  }
  // A budget sizes the plan itself, as without goal_intervals.
  r.budget_steps = 10;
  r.level = -1;
  EXPECT_EQ(planner->plan(r).dense.rows(), 11);
  for (const auto& [extra, field] : std::vector<std::pair<std::string, std::string>>{
           {"goal_intervals: [6, 3]\n", "goal_intervals must ascend within [1, top_intervals = 6]"},
           {"goal_intervals: [3, 7]\n", "goal_intervals must ascend within [1, top_intervals = 6]"},
           {"goal_intervals: [3]\ngoal_interval_slack: 2\n",
            "goal_interval_slack must be in [0, 1]"},
           {"goal_intervals: three\n", "goal_intervals"}}) {
    try {
      spans(extra);
      FAIL() << extra;
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
}

TEST_F(PlannerTest, EscalationPlansAnInfeasiblePlanAgainFromHigherLevelsAndKeepsTheMoreFeasible) {
  auto plain = hmdWithLayout("no-escalation", "");
  auto escalating = hmdWithLayout("escalation", "escalate_infeasible: true\n");
  // The tiny model's plans often leave the maze: over near goals (where the depth head picks a
  // level below the top) some are infeasible, and each is escalated or kept as it was.
  int below_top = 0;
  int infeasible = 0;
  int escalated = 0;
  for (const Eigen::Vector2d& goal :
       {Eigen::Vector2d(3.0, 1.1), Eigen::Vector2d(3.0, 1.3), Eigen::Vector2d(2.9, 1.2)}) {
    for (uint64_t seed = 0; seed < 12; ++seed) {
      auto r = request({3.0, 1.0, 0.0, 0.0}, goal);
      r.seed = seed;
      const PlanResult base = plain->plan(r);
      const PlanResult kept = escalating->plan(r);
      if (base.start_level == 3) {
        EXPECT_LT((kept.dense - base.dense).norm(), kExact) << "seed " << seed;
        continue;
      }
      ++below_top;
      if (base.feasibility >= 1.0) {
        EXPECT_EQ(kept.start_level, base.start_level) << "seed " << seed;
        EXPECT_LT((kept.dense - base.dense).norm(), kExact) << "seed " << seed;
        continue;
      }
      ++infeasible;
      if (kept.start_level == base.start_level) {
        EXPECT_LT((kept.dense - base.dense).norm(), kExact) << "seed " << seed;
      } else {
        ++escalated;
        EXPECT_GT(kept.start_level, base.start_level) << "seed " << seed;
        EXPECT_GT(kept.feasibility, base.feasibility) << "seed " << seed;
      }
    }
  }
  const std::string counts = std::to_string(below_top) + " below the top, " +
                             std::to_string(infeasible) + " infeasible, " +
                             std::to_string(escalated) + " escalated";
  EXPECT_GE(below_top, 1) << counts;
  EXPECT_GE(infeasible, 1) << counts;
  EXPECT_GE(escalated, 1) << counts;
  // A forced level is the caller's: it is kept however infeasible its plan.
  auto forced = request({3.0, 1.0, 0.0, 0.0}, {3.0, 1.6});
  forced.level = 1;
  EXPECT_EQ(escalating->plan(forced).start_level, 1);
  try {
    hmdWithLayout("bad-escalation", "escalate_infeasible: sometimes\n");
    FAIL() << "a non-boolean escalate_infeasible was accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("escalate_infeasible"), std::string::npos) << e.what();
  }
}

TEST_F(PlannerTest, FixedHorizonPlannersRefuseABudget) {
  for (const char* kind : {"hd", "diffuser"}) {
    auto planner = loadPlanner((root_ / kind).string());
    EXPECT_FALSE(planner->sizesPlan());
    auto r = request({3.0, 1.0, 0.0, 0.0}, {1.0, 1.0});
    r.budget_steps = 8;
    try {
      planner->plan(r);
      ADD_FAILURE() << kind << " accepted a budget";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("budget_steps: the " + std::string(kind) +
                                           " planner plans a fixed horizon"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST_F(PlannerTest, RouteKeeperAimsAtTheFirstPlanStateDueAfterTheLookahead) {
  const auto scene = hmd_sim::makeSceneAdapter("maze2d-umaze");
  PlanResult first;
  first.dense.resize(6, 4);
  first.dense << 3.0, 1.0, 0, 0,  //
      3.0, 1.5, 0, 0,             //
      3.0, 2.0, 0, 0,             // due at step 2
      3.0, 2.5, 0, 0,             //
      0.0, 0.0, 0, 0,             // due at 4, in a wall cell: skipped
      1.0, 1.0, 0, 0;             // the goal, due at 5
  const RouteKeeper keeper(first, {1.0, 1.0}, 2);
  RouteKeeper::Target target = keeper.targetAt(0, *scene);
  EXPECT_EQ(target.goal.head<2>(), Eigen::Vector2d(3.0, 2.0));
  EXPECT_EQ(target.budget_steps, 2);
  target = keeper.targetAt(1, *scene);
  EXPECT_EQ(target.goal.head<2>(), Eigen::Vector2d(3.0, 2.5));
  EXPECT_EQ(target.budget_steps, 2);
  target = keeper.targetAt(2, *scene);  // state 4 is in a wall, then only the goal
  EXPECT_EQ(target.goal.head<2>(), Eigen::Vector2d(1.0, 1.0));
  EXPECT_EQ(target.budget_steps, 3);
  EXPECT_EQ(keeper.targetAt(9, *scene).budget_steps, 2);  // overdue: the lookahead
  EXPECT_THROW(RouteKeeper(PlanResult{}, {1.0, 1.0}, 2), std::invalid_argument);
  EXPECT_THROW(RouteKeeper(first, {1.0, 1.0}, 0), std::invalid_argument);
}

TEST_F(PlannerTest, AppPicksALowerLevelForANearGoalThanForAFarOne) {
  auto planner = loadPlanner((root_ / "hmd").string());
  auto* hmd = dynamic_cast<RecursivePlanner*>(planner.get());
  ASSERT_NE(hmd, nullptr);
  const int near = hmd->ponder({3.0, 1.0}, {3.0, 1.1});
  const int far = hmd->ponder({3.0, 1.0}, {1.0, 1.0});
  EXPECT_LT(near, far);
  EXPECT_EQ(depth_->levelFor(5), 1);
  EXPECT_EQ(depth_->levelFor(7), 2);
  EXPECT_EQ(depth_->levelFor(1000), 3);
  const PlanResult automatic = planner->plan(request({3.0, 1.0, 0.0, 0.0}, {3.0, 1.1}));
  EXPECT_EQ(automatic.start_level, near);
}

TEST_F(PlannerTest, SameSeedSamePlanAndCandidatesAreBatched) {
  auto planner = loadPlanner((root_ / "hmd").string());
  auto r = request({3.0, 3.0, 0.0, 0.0}, {1.0, 2.0});
  EXPECT_TRUE(planner->plan(r).dense.isApprox(planner->plan(r).dense));
  EXPECT_EQ(planner->plan(r).candidate_feasibility.size(), 1U);
  // Four candidates in one batch: the kept plan is the most feasible of them, and the cheapest
  // (shortest) among equally feasible ones.
  r.candidates = 4;
  const PlanResult best = planner->plan(r);
  ASSERT_EQ(best.candidate_feasibility.size(), 4U);
  ASSERT_EQ(best.candidate_cost.size(), 4U);
  const double most =
      *std::max_element(best.candidate_feasibility.begin(), best.candidate_feasibility.end());
  EXPECT_DOUBLE_EQ(best.feasibility, most);
  EXPECT_DOUBLE_EQ(best.feasibility, planner->scene().planFeasibility(best.dense));
  const double cost = planner->scene().planCost(best.dense);
  for (size_t c = 0; c < 4; ++c) {
    if (best.candidate_feasibility[c] >= most - 1e-12) EXPECT_LE(cost, best.candidate_cost[c]);
  }
  EXPECT_TRUE(std::find(best.candidate_cost.begin(), best.candidate_cost.end(), cost) !=
              best.candidate_cost.end());
}

TEST_F(PlannerTest, BadRequestsNameTheProblem) {
  auto planner = loadPlanner((root_ / "hmd").string());
  auto expectError = [&](const PlanRequest& r, const std::string& text) {
    try {
      planner->plan(r);
      ADD_FAILURE() << "accepted a request that should fail with: " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  const Eigen::Vector4d start(3.0, 1.0, 0.0, 0.0);
  PlanRequest r = request(start, {1.0, 1.0});
  r.objective = "return";
  expectError(r, "objective: 'return'");
  r.objective = "reward";
  expectError(r, "objective: expected 'goal' or 'return', got 'reward'");
  r.objective = "goal";
  EXPECT_NO_THROW(planner->plan(r));
  r.start = Eigen::Vector2d(3.0, 1.0);
  expectError(r, "start: expected 4 values");
  r = request(start, {1.0, 1.0});
  r.goal = Eigen::Vector3d(1, 1, 1);
  expectError(r, "goal: expected 2");
  expectError(request({NAN, 1.0, 0.0, 0.0}, {1.0, 1.0}), "start: entry 0 is not finite");
  expectError(request({0.0, 0.0, 0.0, 0.0}, {1.0, 1.0}),
              "start (0.000, 0.000) lies in wall cell (0, 0)");
  expectError(request(start, {2.0, 2.0}), "goal (2.000, 2.000) lies in wall cell (2, 2)");
  expectError(request(start, {9.0, 1.0}), "off the map");
  r = request(start, {1.0, 1.0});
  r.level = 4;
  expectError(r, "level: 4 is out of range");
  r.level = 0;
  expectError(r, "level: 0 is out of range");
  r = request(start, {1.0, 1.0});
  r.sampler = "euler";
  expectError(r, "sampler: 'euler' is unknown");
  r = request(start, {1.0, 1.0});
  r.budget_steps = -1;
  expectError(r, "budget_steps: must be >= 0");
  r = request(start, {1.0, 1.0});
  r.eta = 1.5;
  expectError(r, "eta: expected a negative value");
  r.eta = NAN;
  expectError(r, "eta: expected a negative value");
  EXPECT_NO_THROW(planner->plan(request(start, {1.0, 1.0})));  // still serves
}

TEST_F(PlannerTest, HdBatchesEverySegmentBetweenItsSubgoals) {
  auto planner = loadPlanner((root_ / "hd").string());
  ASSERT_EQ(planner->kind(), "hd");
  const auto r = request({3.0, 1.0, 0.0, 0.0}, {1.0, 1.0});
  const PlanResult plan = planner->plan(r);
  ASSERT_EQ(plan.levels.size(), 2U);
  ASSERT_EQ(plan.levels[0].states.rows(), 7);
  ASSERT_EQ(plan.dense.rows(), 25);
  for (Eigen::Index k = 0; k < 7; ++k) {
    EXPECT_LT((plan.dense.row(4 * k) - plan.levels[0].states.row(k)).norm(), 1e-4) << k;
  }
  EXPECT_LT((plan.dense.row(0).transpose() - r.start).norm(), kExact);
}

TEST_F(PlannerTest, DiffuserPlansTheWholeHorizonWithActions) {
  auto planner = loadPlanner((root_ / "diffuser").string());
  ASSERT_EQ(planner->kind(), "diffuser");
  const auto r = request({3.0, 1.0, 0.0, 0.0}, {1.0, 1.0});
  const PlanResult plan = planner->plan(r);
  EXPECT_EQ(plan.dense.rows(), 24);
  EXPECT_EQ(plan.actions.rows(), 23);
  EXPECT_LT((plan.dense.row(0).transpose() - r.start).norm(), kExact);
  EXPECT_LT((plan.dense.row(23).head<2>().transpose() - r.goal).norm(), kExact);
}

TEST_F(PlannerTest, EvaluationReportsEverySeed) {
  auto planner = loadPlanner((root_ / "hmd").string());
  EvalConfig config;
  config.seeds = 3;
  config.task = "multi";
  const EvalSummary summary = evaluate(*planner, config);
  ASSERT_EQ(summary.episodes.size(), 3U);
  const std::string json = toJson(summary);
  for (const char* key : {"\"mean\"", "\"stderr\"", "\"seeds\": 3", "\"scores\"", "\"protocol\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
  EXPECT_EQ(summary.protocol.sampler, planner->defaultSettings().sampler);
  EXPECT_EQ(summary.protocol.steps, planner->defaultSettings().steps);
  EXPECT_EQ(summary.protocol.eta, planner->defaultSettings().eta);
  EXPECT_EQ(summary.protocol.candidates, planner->defaultCandidates());
  EXPECT_EQ(summary.protocol.replan_every, 0);
  const std::string steps = "\"steps\": " + std::to_string(planner->defaultSettings().steps);
  EXPECT_NE(json.find(steps), std::string::npos) << json.substr(0, 600);
  config.task = "double";
  EXPECT_THROW(evaluate(*planner, config), std::invalid_argument);
  config.task = "single";
  config.seeds = 1;
  config.controller = "progress";
  EXPECT_EQ(evaluate(*planner, config).protocol.controller, "progress");
  config.controller = "nearest";
  try {
    evaluate(*planner, config);
    ADD_FAILURE() << "controller 'nearest' was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "controller: 'nearest' for task 'single', expected pd, progress or actions");
  }
}

TEST_F(PlannerTest, ClosedLoopEvaluationReplansOnScheduleWithItsOwnStepCount) {
  auto planner = loadPlanner((root_ / "hmd").string());
  EvalConfig config;
  config.seeds = 2;
  config.replan_every = 5;
  config.replan_steps = 2;
  const EvalSummary summary = evaluate(*planner, config);
  const auto scene_env = planner->scene().makeEnv();
  hmd_sim::Env& env = *scene_env;
  const int expected = (env.episodeSteps() - 1) / config.replan_every;
  for (const auto& episode : summary.episodes) {
    EXPECT_EQ(episode.replans, expected);
    EXPECT_GT(episode.replan_seconds, 0.0);
    EXPECT_EQ(episode.executed.rows(), env.episodeSteps() + 1);
  }
  EXPECT_GT(summary.mean_replan_seconds, 0.0);
  EXPECT_NE(toJson(summary).find("\"mean_replan_seconds\""), std::string::npos);
  EXPECT_EQ(summary.protocol.replan_every, 5);
  EXPECT_EQ(summary.protocol.replan_steps, 2);
  EXPECT_NE(toJson(summary).find("\"replan_every\": 5, \"replan_steps\": 2"), std::string::npos);
  config.replan_lookahead = 0;
  EXPECT_THROW(evaluate(*planner, config), std::invalid_argument);
  config.replan_lookahead = 30;
  config.replan_every = -2;  // -1 is the task's default
  EXPECT_THROW(evaluate(*planner, config), std::invalid_argument);
}

// eta = 1 draws fresh noise at every DDIM step, so with the same seed the plan changes; the
// conditioned start and goal stay exact either way.
TEST_F(PlannerTest, EtaOverridesTheDefaultSamplerNoise) {
  auto planner = loadPlanner((root_ / "hmd").string());
  auto r = request({3.0, 1.0, 0.0, 0.0}, {1.0, 1.0});
  r.level = 2;
  r.eta = 0.0;
  const PlanResult deterministic = planner->plan(r);
  EXPECT_EQ(planner->plan(r).dense, deterministic.dense);
  r.eta = 1.0;
  const PlanResult noisy = planner->plan(r);
  ASSERT_EQ(noisy.dense.rows(), deterministic.dense.rows());
  EXPECT_GT((noisy.dense - deterministic.dense).norm(), 1e-3);
  EXPECT_LT((noisy.dense.row(0).transpose() - r.start).norm(), kExact);
  EXPECT_LT((noisy.dense.bottomRows(1).leftCols(2).transpose() - r.goal).norm(), kExact);
}

TEST_F(PlannerTest, BrokenPlannerFilesNameTheFileAndField) {
  const fs::path dir = root_ / "broken";
  fs::create_directories(dir);
  EXPECT_THROW(loadPlanner(dir.string()), ModelError);
  write(dir / "planner.yaml", "format: hmd_planner/1\nkind: teleport\nscene: maze2d-umaze\n");
  try {
    loadPlanner(dir.string());
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'kind'"), std::string::npos) << e.what();
  }
  write(dir / "planner.yaml", "format: hmd_planner/1\nkind: hmd\nscene: maze2d-nowhere\n");
  EXPECT_THROW(loadPlanner(dir.string()), ModelError);
  write(dir / "planner.yaml", "format: hmd_planner/1\nkind: hmd\nscene: maze2d-umaze\neta: 2\n");
  try {
    loadPlanner(dir.string());
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'eta' must be in [0, 1]"), std::string::npos)
        << e.what();
  }
  fs::copy(root_ / "hmd", dir / "hmd", fs::copy_options::recursive);
  write(dir / "hmd" / "planner.yaml",
        "format: hmd_planner/1\nkind: hmd\nscene: maze2d-large\ndiffusion: diffusion\n"
        "strides: [1, 2, 4]\ntop_intervals: 6\nwindow: 8\n");
  try {
    loadPlanner((dir / "hmd").string());
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("trained on 'maze2d-umaze'"), std::string::npos)
        << e.what();
  }
}

TEST(PdController, FollowsTheNextDenseStateAndAimsAtTheGoalOnlyNearIt) {
  PlanResult plan;
  plan.dense.resize(3, 4);
  plan.dense << 0, 0, 0, 0,  //
      1, 0, 1, 0,            //
      2, 0, 0, 0;
  plan.actions.resize(2, 2);
  plan.actions << 0.3, -0.3,  //
      0.7, 0.1;
  PdController pd(Eigen::Vector2d(5.0, 0.0), 0.5);
  pd.follow(plan);
  // a = (waypoint_xy - xy) + (waypoint_v - v), waypoint = plan[step + 1].
  EXPECT_EQ(pd.action(Eigen::Vector4d(0, 0, 0, 0), 0), Eigen::Vector2d(2.0, 0.0));
  EXPECT_EQ(pd.action(Eigen::Vector4d(1, 1, 0, 0), 1), Eigen::Vector2d(1.0, -1.0));
  // Past the plan's end: its last state, at rest.
  EXPECT_EQ(pd.action(Eigen::Vector4d(0, 0, 0, 1), 9), Eigen::Vector2d(2.0, -1.0));
  // Within the free radius of the goal: the goal itself, at rest.
  const Eigen::VectorXd near = pd.action(Eigen::Vector4d(4.8, 0, 0, 0), 0);
  EXPECT_NEAR(near[0], 0.2, 1e-12);
  EXPECT_NEAR(near[1], 0.0, 1e-12);

  PlannedActionController planned(Eigen::Vector2d(5.0, 0.0), 0.5);
  planned.follow(plan);
  EXPECT_EQ(planned.action(Eigen::Vector4d(0, 0, 0, 0), 1), Eigen::Vector2d(0.7, 0.1));
  EXPECT_EQ(planned.action(Eigen::Vector4d(0, 0, 0, 0), 2), Eigen::Vector2d(2.0, 0.0));
  EXPECT_NEAR(planned.action(Eigen::Vector4d(4.8, 0, 0, 0), 0)[0], 0.2, 1e-12);
}

TEST(PdController, WithProgressTrackingAimsAfterTheNearestPlanStateAndNeverBack) {
  PlanResult plan;
  plan.dense.resize(10, 4);
  for (int i = 0; i < 10; ++i) plan.dense.row(i) << i, 0, 1, 0;  // along x at speed 1
  PdController clock(Eigen::Vector2d(20.0, 0.0), 0.5);
  PdController progress(Eigen::Vector2d(20.0, 0.0), 0.5, PlanTracking::kProgress);
  clock.follow(plan);
  progress.follow(plan);
  // Behind the plan's clock at step 6: the clock aims at state 7, progress at the state after
  // the nearest one (1), so at (2, 0) moving at 1.
  EXPECT_NEAR(clock.action(Eigen::Vector4d(1.2, 0, 0, 0), 6)[0], 5.8 + 1.0, 1e-12);
  const Eigen::VectorXd behind = progress.action(Eigen::Vector4d(1.2, 0, 0, 0), 6);
  EXPECT_NEAR(behind[0], 0.8 + 1.0, 1e-12);
  EXPECT_NEAR(behind[1], 0.0, 1e-12);
  // Pushed back past state 0's side: the search starts at the progress made, state 1.
  EXPECT_NEAR(progress.action(Eigen::Vector4d(0.1, 0, 0, 0), 7)[0], 1.9 + 1.0, 1e-12);
  // Near the plan's last state: that state, at rest.
  EXPECT_NEAR(progress.action(Eigen::Vector4d(8.9, 0, 0, 0), 8)[0], 0.1, 1e-12);
  // A fresh plan starts the progress over.
  progress.follow(plan);
  EXPECT_NEAR(progress.action(Eigen::Vector4d(0.1, 0, 0, 0), 0)[0], 0.9 + 1.0, 1e-12);
}

TEST_F(PlannerTest, TheClosedLoopReplansOnItsScheduleWithDerivedSeedsAlongTheFirstRoute) {
  auto planner = loadPlanner((root_ / "hmd").string());
  const hmd_sim::EpisodeSetup setup = planner->scene().evaluationEpisode("single", 1);
  std::vector<PlanRequest> asked;
  ClosedLoop loop(
      [&](const PlanRequest& r) {
        asked.push_back(r);
        return planner->plan(r);
      },
      planner->sceneAdapter(), ReplanSchedule{4, 2, 6},
      std::make_unique<PdController>(setup.goal.head<2>(), 0.5));
  runEpisodeStart(loop, *planner, setup, 13);
  EXPECT_TRUE(loop.firstPlan().sized);
  ASSERT_EQ(asked.size(), 4U);  // the first plan, then replans at steps 4, 8 and 12
  EXPECT_EQ(loop.replans(), 3);
  EXPECT_FALSE(asked[0].first_segment_only);
  for (size_t k = 1; k < asked.size(); ++k) {
    EXPECT_EQ(asked[k].seed, 7 * 1000003ULL + 4 * k);
    EXPECT_TRUE(asked[k].first_segment_only);
    EXPECT_EQ(asked[k].steps, 2);
    EXPECT_EQ(asked[k].sampler, "ddim");
    // Route keeping: a state of the first route (a full observation) with a step budget.
    EXPECT_GT(asked[k].budget_steps, 0);
    EXPECT_TRUE(planner->scene().stateFits(asked[k].goal));
  }
  EXPECT_THROW(ClosedLoop([&](const PlanRequest& r) { return planner->plan(r); },
                          planner->sceneAdapter(), ReplanSchedule{-1, 0, 26},
                          std::make_unique<PdController>(setup.goal.head<2>(), 0.5)),
               std::invalid_argument);
}

// The lean U-Net forward is the same function as LibTorch's: forcing either gives the same plan
// for a seed (to float rounding), and planner.yaml's inference field is checked by name.
TEST_F(PlannerTest, LeanAndEagerInferenceGiveTheSamePlanAndTheFieldIsChecked) {
  auto r = request({3.0, 1.0, 0.0, 0.0}, {1.0, 1.0});
  r.level = 3;
  const PlanResult eager = loadPlanner((root_ / "hmd").string(), InferencePath::kEager)->plan(r);
  const PlanResult lean = loadPlanner((root_ / "hmd").string(), InferencePath::kLean)->plan(r);
  ASSERT_EQ(lean.dense.rows(), eager.dense.rows());
  EXPECT_LT((lean.dense - eager.dense).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_GT(eager.dense.rows(), 1);

  const fs::path dir = root_ / "inference";
  fs::create_directories(dir);
  std::ifstream in(root_ / "hmd" / "planner.yaml");
  std::stringstream yaml;
  yaml << in.rdbuf();
  const std::string text = yaml.str();
  for (const auto& entry : fs::directory_iterator(root_ / "hmd")) {
    if (entry.is_directory() && !fs::exists(dir / entry.path().filename())) {
      fs::create_directory_symlink(entry.path(), dir / entry.path().filename());
    }
  }
  write(dir / "planner.yaml", text + "inference: fastest\n");
  try {
    loadPlanner(dir.string());
    FAIL() << "accepted inference: fastest";
  } catch (const ModelError& e) {
    EXPECT_NE(
        std::string(e.what()).find("field 'inference' is 'fastest', expected auto, eager or lean"),
        std::string::npos)
        << e.what();
  }
  write(dir / "planner.yaml", text + "inference: lean\n");
  EXPECT_LT((loadPlanner(dir.string())->plan(r).dense - eager.dense).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(WarmStart, ShiftsTheLevelOfTheSameStrideAndHoldsItsLastState) {
  WarmStart warm;
  Eigen::MatrixXd coarse(3, 2);
  coarse << 0, 0, 4, 8, 8, 16;  // stride 4: steps 0, 4, 8
  Eigen::MatrixXd dense(3, 2);
  dense << 0, 0, 1, 2, 2, 4;  // stride 1: steps 0, 1, 2
  warm.levels = {{2, 4, coarse}, {1, 1, dense}};
  warm.steps_executed = 2;
  // Stride 4, two steps in: half-way between rows 0 and 1, then 1 and 2, then held at the end.
  const Eigen::MatrixXd shifted = *warm.window(4, 0, 3);
  EXPECT_TRUE(shifted.row(0).isApprox(Eigen::RowVector2d(2, 4)));
  EXPECT_TRUE(shifted.row(1).isApprox(Eigen::RowVector2d(6, 12)));
  EXPECT_TRUE(shifted.row(2).isApprox(Eigen::RowVector2d(8, 16)));
  // A window starting 4 steps further on, at the dense level: past its end, so held.
  const Eigen::MatrixXd later = *warm.window(1, 4, 2);
  EXPECT_TRUE(later.row(0).isApprox(Eigen::RowVector2d(2, 4)));
  EXPECT_TRUE(later.row(1).isApprox(Eigen::RowVector2d(2, 4)));
  EXPECT_FALSE(warm.window(2, 0, 3).has_value());  // no level of stride 2
  EXPECT_FALSE(warm.actionWindow(0, 2).has_value());
  warm.actions = Eigen::MatrixXd::Identity(2, 2);
  EXPECT_TRUE(warm.actionWindow(-2, 1)->row(0).isApprox(Eigen::RowVector2d(1, 0)));
  EXPECT_FALSE(warm.active());
}

// A warm start plans from the previous plan shifted by the steps executed: the same seed and
// prior give the same plan, another prior another plan, and every field of it is checked by name.
TEST_F(PlannerTest, AWarmStartIsReproducibleFollowsItsPriorAndIsChecked) {
  for (const std::string kind : {"hmd", "hd", "diffuser"}) {
    SCOPED_TRACE(kind);
    auto planner = loadPlanner((root_ / kind).string());
    PlanRequest r = request({3.0, 1.0, 0.0, 0.0}, {1.0, 1.0});
    const PlanResult cold = planner->plan(r);
    PlanRequest other = r;
    other.seed = 11;
    const PlanResult elsewhere = planner->plan(other);
    r.warm_start = {cold.levels, cold.actions, 2, 0.5};
    const PlanResult warm = planner->plan(r);
    EXPECT_TRUE(warm.dense.isApprox(planner->plan(r).dense));
    EXPECT_FALSE(warm.dense.isApprox(cold.dense, 1e-6));
    PlanRequest from_elsewhere = r;
    from_elsewhere.warm_start = {elsewhere.levels, elsewhere.actions, 2, 0.5};
    EXPECT_FALSE(warm.dense.isApprox(planner->plan(from_elsewhere).dense, 1e-6));
    EXPECT_NEAR(warm.dense(0, 0), 3.0, 1e-4);  // the start is still inpainted

    auto refused = [&](const PlanRequest& bad, const std::string& field) {
      try {
        planner->plan(bad);
        ADD_FAILURE() << "accepted a bad " << field;
      } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
      }
    };
    PlanRequest bad = r;
    bad.warm_start.noise = 1.5;
    refused(bad, "warm_start.noise");
    bad = r;
    bad.warm_start.steps_executed = -1;
    refused(bad, "warm_start.steps_executed");
    bad = r;
    bad.warm_start.levels.front().states = Eigen::MatrixXd::Zero(3, 2);
    refused(bad, "warm_start.levels[0].states");
    bad = r;
    bad.warm_start.levels.front().stride = 0;
    refused(bad, "warm_start.levels[0].stride");
    bad = r;
    bad.warm_start.levels.clear();
    refused(bad, "warm_start.levels");
    bad = r;
    bad.warm_start.actions = Eigen::MatrixXd::Constant(3, 5, 0.0);
    refused(bad, "warm_start.actions");
  }
}

// With warm_start_noise set, every replan carries the plan being followed and the steps taken
// on it; a warm start without replanning, or out of range, is refused.
TEST_F(PlannerTest, TheClosedLoopWarmStartsEachReplanFromThePlanItFollows) {
  auto planner = loadPlanner((root_ / "hmd").string());
  const hmd_sim::EpisodeSetup setup = planner->scene().evaluationEpisode("single", 1);
  std::vector<PlanRequest> asked;
  std::vector<PlanResult> answered;
  ClosedLoop loop(
      [&](const PlanRequest& r) {
        asked.push_back(r);
        answered.push_back(planner->plan(r));
        return answered.back();
      },
      planner->sceneAdapter(), ReplanSchedule{3, 2, 6, 0.4},
      std::make_unique<PdController>(setup.goal.head<2>(), 0.5));
  runEpisodeStart(loop, *planner, setup, 7);
  ASSERT_EQ(asked.size(), 3U);  // the first plan, then replans at steps 3 and 6
  EXPECT_FALSE(asked[0].warm_start.active());
  for (size_t k = 1; k < asked.size(); ++k) {
    const WarmStart& warm = asked[k].warm_start;
    EXPECT_DOUBLE_EQ(warm.noise, 0.4);
    EXPECT_EQ(warm.steps_executed, 3);
    ASSERT_EQ(warm.levels.size(), answered[k - 1].levels.size());
    for (size_t l = 0; l < warm.levels.size(); ++l) {
      EXPECT_TRUE(warm.levels[l].states.isApprox(answered[k - 1].levels[l].states));
    }
  }
  EXPECT_THROW(ClosedLoop([&](const PlanRequest& r) { return planner->plan(r); },
                          planner->sceneAdapter(), ReplanSchedule{3, 2, 6, 1.5},
                          std::make_unique<PdController>(setup.goal.head<2>(), 0.5)),
               std::invalid_argument);
  EvalConfig open_loop;
  open_loop.seeds = 1;
  open_loop.warm_start_noise = 0.5;  // a goal task follows its first plan: nothing to warm-start
  EXPECT_THROW(evaluate(*planner, open_loop), std::invalid_argument);
}
