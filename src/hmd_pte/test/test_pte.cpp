#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "hmd_planner/planning/model_files.h"
#include "hmd_planner/training/trainer.h"
#include "hmd_pte/pte_run.h"
#include "hmd_sim/dataset_bag.h"
#include "hmd_sim/scene_registry.h"
#include "hmd_sim/scenes/maze2d/collector.h"

namespace fs = std::filesystem;
using namespace hmd_pte;
using hmd_sim::TrajectoryRecord;

namespace {

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A tiny stitcher (16-state bridges, 10 diffusion steps) and inverse dynamics trained here on a
// short-trajectory base set of maze2d-umaze.
class PteTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    torch::set_num_threads(1);
    root_ = fs::temp_directory_path() / ("hmd_pte_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    hmd_sim::CollectConfig collect;
    collect.scene = "maze2d-umaze";
    collect.kind = hmd_sim::CollectKind::kBase;
    collect.transitions = 8000;
    collect.base_max_cells = 3;
    collect.base_min_length = 20;
    collect.base_max_length = 70;
    collect.threads = 1;
    base_ = hmd_sim::collect(collect);
    hmd_sim::writeDatasetBag(basePath(), base_);

    using namespace hmd_planner;
    const TrajectoryDataset data(base_, Normalizer::Kind::kLimits);
    DiffusionObjective stitcher(
        data, UNetConfig{4, 16, {1, 2}, 5, 0}, DiffusionConfig{10, false, true, 0, 1.0},
        {{0, {16, 1, false}, {{0}, {0, 15}, {0, 12, 13, 14, 15}}}}, ConditionMode::kStart, 0);
    train(data, stitcher, "models/stitcher", 3000);
    HeadObjective inverse(data, HeadObjective::Head::kInverseDynamics, {64, 64}, 0);
    train(data, inverse, "models/inverse_dynamics", 300);
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  static void train(const hmd_planner::TrajectoryDataset& data,
                    hmd_planner::TrainingObjective& objective, const std::string& out,
                    int64_t steps) {
    hmd_planner::TrainerConfig config;
    config.steps = steps;
    config.batch = 32;
    config.learning_rate = 2e-3;
    config.ema_start = steps / 2;
    config.log_every = steps;
    config.checkpoint_every = steps;
    config.threads = 1;
    hmd_planner::Trainer(objective, data.normalizer(), config,
                         {"maze2d-umaze", 4, 2, {"memory"}, "test"}, (root_ / out).string())
        .run(false);
  }

  static std::string basePath() { return (root_ / "d0.bag").string(); }

  static PteRunSpec spec(const std::string& out, Strategy strategy, int rounds) {
    PteRunSpec s;
    s.scene = "maze2d-umaze";
    s.base_bag = basePath();
    s.models_dir = (root_ / "models").string();
    s.out_dir = (root_ / out).string();
    s.config.strategy = strategy;
    s.config.rounds = rounds;
    s.config.stitches = 24;
    s.config.seed = 5;
    s.config.threads = 1;
    s.config.max_attempts_per_stitch = 200;
    s.config.stitch.delta = 0.25;
    s.config.stitch.max_prefix = 3;
    s.config.stitch.min_bridge_index = 4;
    s.config.stitch.steps = 10;
    s.config.stitch.smooth_iterations = 10;
    s.config.stitch.batch = 32;
    return s;
  }

  static fs::path root_;
  static std::vector<TrajectoryRecord> base_;
};
fs::path PteTest::root_;
std::vector<TrajectoryRecord> PteTest::base_;

}  // namespace

TEST_F(PteTest, LinearRoundsGrowAndEveryStitchIsFeasible) {
  const PteRunSpec s = spec("linear", Strategy::kLinear, 3);
  const auto rounds = runPte(s);
  ASSERT_EQ(rounds.size(), 4U);
  const auto scene = hmd_sim::makeSceneAdapter("maze2d-umaze");
  // What the dynamics allow per step: D0's largest step (the velocity clip, 5 m/s, plus one step
  // of full thrust, 0.24 m/s, times dt, and a little contact push) with the default margin.
  const double d0_step = BridgeCheck::largestStep(base_, scene->reachDims());
  EXPECT_LE(d0_step, 0.055);
  const double allowed = d0_step * s.config.stitch.step_margin;
  std::set<uint64_t> base_ids;
  for (const auto& b : base_) base_ids.insert(b.id);
  std::vector<TrajectoryRecord> previous = base_;
  for (int r = 0; r <= 3; ++r) {
    EXPECT_DOUBLE_EQ(loadRoundStats(roundStatsPath(s.out_dir, r)).union_coverage,
                     rounds[r].union_coverage)
        << "round " << r;
  }
  EXPECT_DOUBLE_EQ(rounds[0].union_coverage, rounds[0].dataset.coverage);
  EXPECT_DOUBLE_EQ(rounds[1].union_coverage, rounds[1].dataset.coverage);
  for (int r = 1; r <= 3; ++r) {
    EXPECT_GT(rounds[r].dataset.mean_length, rounds[r - 1].dataset.mean_length) << "round " << r;
    EXPECT_GE(rounds[r].union_coverage, rounds[r].dataset.coverage) << "round " << r;
    if (r > 1) EXPECT_GE(rounds[r].union_coverage, rounds[r - 1].union_coverage) << "round " << r;
    const auto trajectories = hmd_sim::readDatasetBag(roundBagPath(s.out_dir, r));
    ASSERT_EQ(trajectories.size(), 24U);
    std::set<uint64_t> previous_ids;
    for (const auto& p : previous) previous_ids.insert(p.id);
    for (const auto& t : trajectories) {
      EXPECT_EQ(t.round, static_cast<uint32_t>(r));
      EXPECT_EQ(t.source, hmd_sim::TrajectorySource::kPte);
      ASSERT_EQ(t.parent_ids.size(), 2U);
      EXPECT_TRUE(previous_ids.count(t.parent_ids[0])) << "source from D(r-1)";
      EXPECT_TRUE(base_ids.count(t.parent_ids[1])) << "Linear keeps T = D0";
      EXPECT_EQ(static_cast<int>(t.actions.size()), t.length() * 2);
      double largest = 0.0;
      for (int i = 0; i < t.length(); ++i) {
        const float* x = t.observationAt(i);
        EXPECT_TRUE(scene->stateFits(Eigen::Vector2d(x[0], x[1]))) << "state " << i;
        if (i > 0) {
          const float* p = t.observationAt(i - 1);
          largest = std::max(largest, static_cast<double>(std::hypot(x[0] - p[0], x[1] - p[1])));
        }
      }
      EXPECT_LE(largest, allowed + 1e-6);
      // The trajectory ends with its whole target and starts with its whole source.
      const TrajectoryRecord& target = *std::find_if(
          base_.begin(), base_.end(), [&](const auto& b) { return b.id == t.parent_ids[1]; });
      ASSERT_GT(t.length(), target.length());
      EXPECT_TRUE(std::equal(target.observations.begin(), target.observations.end(),
                             t.observations.end() - static_cast<long>(target.observations.size())));
      EXPECT_EQ(t.goal, target.goal);
    }
    previous = trajectories;
  }
}

TEST_F(PteTest, ExponentialDrawsTargetsFromThePreviousRound) {
  const PteRunSpec s = spec("exponential", Strategy::kExponential, 2);
  const auto rounds = runPte(s);
  const auto round1 = hmd_sim::readDatasetBag(roundBagPath(s.out_dir, 1));
  std::set<uint64_t> ids;
  for (const auto& t : round1) ids.insert(t.id);
  for (const auto& t : hmd_sim::readDatasetBag(roundBagPath(s.out_dir, 2))) {
    EXPECT_TRUE(ids.count(t.parent_ids[0]));
    EXPECT_TRUE(ids.count(t.parent_ids[1]));
  }
  EXPECT_GT(rounds[2].dataset.mean_length, 1.5 * rounds[1].dataset.mean_length);
}

TEST_F(PteTest, ResumedRunAfterAKillWritesTheSameBagsAndLeavesFinishedRoundsUntouched) {
  const PteRunSpec straight = spec("straight", Strategy::kLinear, 3);
  const auto straight_rounds = runPte(straight);

  const PteRunSpec killed = spec("killed", Strategy::kLinear, 3);
  PteRunEvents kill;
  kill.progress = [](const RoundProgress& p) {
    if (p.round == 3) throw std::runtime_error("simulated kill");
  };
  EXPECT_THROW(runPte(killed, kill), std::runtime_error);
  EXPECT_TRUE(fs::exists(roundBagPath(killed.out_dir, 2)));
  EXPECT_FALSE(fs::exists(roundBagPath(killed.out_dir, 3)));
  std::ofstream(roundBagPath(killed.out_dir, 3) + ".tmp") << "half-written";
  const auto round1_time = fs::last_write_time(roundBagPath(killed.out_dir, 1));

  std::vector<std::pair<int, bool>> started;
  PteRunEvents watch;
  watch.round_started = [&](int r, bool resumed) { started.emplace_back(r, resumed); };
  const auto resumed_rounds = runPte(killed, watch);
  EXPECT_EQ(started, (std::vector<std::pair<int, bool>>{{1, true}, {2, true}, {3, false}}));
  EXPECT_EQ(fs::last_write_time(roundBagPath(killed.out_dir, 1)), round1_time);
  for (int r = 1; r <= 3; ++r) {
    EXPECT_EQ(readBytes(roundBagPath(killed.out_dir, r)),
              readBytes(roundBagPath(straight.out_dir, r)))
        << "round " << r;
    EXPECT_DOUBLE_EQ(resumed_rounds[r].union_coverage, straight_rounds[r].union_coverage);
  }
}

TEST_F(PteTest, BadInputsFailWithMessagesNamingTheProblem) {
  auto message = [](const PteRunSpec& s) -> std::string {
    try {
      runPte(s);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "no error";
  };
  PteRunSpec empty = spec("empty", Strategy::kLinear, 1);
  empty.base_bag = (root_ / "empty.bag").string();
  hmd_sim::writeDatasetBag(empty.base_bag, {});
  EXPECT_NE(message(empty).find("empty"), std::string::npos) << message(empty);

  PteRunSpec dims = spec("dims", Strategy::kLinear, 1);
  dims.base_bag = (root_ / "dims.bag").string();
  TrajectoryRecord odd = base_.front();
  odd.obs_dim = 2;
  odd.observations.resize(static_cast<size_t>(odd.length()) * 2);
  hmd_sim::writeDatasetBag(dims.base_bag, {odd});
  EXPECT_NE(message(dims).find("dims"), std::string::npos) << message(dims);

  PteRunSpec models = spec("models", Strategy::kLinear, 1);
  models.models_dir = (root_ / "no-such-models").string();
  EXPECT_NE(message(models).find("no-such-models/stitcher"), std::string::npos) << message(models);

  PteRunSpec missing = spec("missing", Strategy::kLinear, 1);
  missing.base_bag = (root_ / "no-such.bag").string();
  EXPECT_NE(message(missing).find("no-such.bag"), std::string::npos) << message(missing);

  PteRunSpec scene = spec("scene", Strategy::kLinear, 1);
  scene.scene = "maze2d-nowhere";
  EXPECT_NE(message(scene).find("maze2d-nowhere"), std::string::npos) << message(scene);

  PteRunSpec budget = spec("budget", Strategy::kLinear, 1);
  budget.config.stitches = 0;
  EXPECT_NE(message(budget).find("budget"), std::string::npos) << message(budget);

  EXPECT_THROW(parseStrategy("quadratic"), std::invalid_argument);

  PteRunSpec first = spec("changed", Strategy::kLinear, 1);
  runPte(first);
  PteRunSpec changed = first;
  changed.config.stitch.delta = 0.3;
  EXPECT_NE(message(changed).find("config.delta"), std::string::npos) << message(changed);
}
