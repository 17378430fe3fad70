// PTE on locomotion's 10-step segments: hopper data from the committed expert actor cut into
// segments, a tiny 10-state stitcher, inverse dynamics and reward head trained here, and the
// family's settings file (config/locomotion-pte.yaml) with a test-sized budget.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "hmd_planner/rl/policy_collector.h"
#include "hmd_planner/training/trainer.h"
#include "hmd_pte/pte_plots.h"
#include "hmd_pte/pte_run.h"
#include "hmd_sim/dataset_bag.h"
#include "hmd_sim/episode_segments.h"
#include "hmd_sim/scene_registry.h"

namespace fs = std::filesystem;
using namespace hmd_pte;
using hmd_sim::TrajectoryRecord;

namespace {

constexpr int kSegment = 10;

class PteSegmentsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    torch::set_num_threads(1);
    root_ = fs::temp_directory_path() / ("hmd_pte_segments_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    hmd_planner::PolicyCollectConfig collect;
    collect.scene = "hopper";
    collect.actor_file = std::string(HMD_PLANNER_DIR) + "/models/policies/hopper-expert/actor.pt";
    collect.transitions = 6000;
    collect.seed = 3;
    collect.threads = 1;
    base_ = new std::vector<TrajectoryRecord>(
        hmd_sim::splitIntoSegments(hmd_planner::collectPolicyEpisodes(collect), kSegment));
    // Every fifth segment ends as if the hopper fell there: PTE must never extend those.
    for (size_t i = 0; i < base_->size(); i += 5) (*base_)[i].terminated = true;
    hmd_sim::writeDatasetBag(basePath(), *base_);

    using namespace hmd_planner;
    const TrajectoryDataset data(*base_, Normalizer::Kind::kGaussian);
    DiffusionObjective stitcher(data, UNetConfig{11, 16, {1, 2}, 5, 0},
                                DiffusionConfig{20, false, false, 0, 1.0},
                                {{0, {kSegment, 1, false}, {{0}, {0, 9}, {0, 8, 9}, {0, 7, 8, 9}}}},
                                ConditionMode::kStart, 0);
    train(data, stitcher, "models/stitcher", 1500);
    HeadObjective inverse(data, HeadObjective::Head::kInverseDynamics, {64, 64}, 1);
    train(data, inverse, "models/inverse_dynamics", 500);
    HeadObjective reward(data, HeadObjective::Head::kReward, {64, 64}, 2);
    train(data, reward, "models/reward", 500);
  }
  static void TearDownTestSuite() {
    delete base_;
    base_ = nullptr;
    fs::remove_all(root_);
  }

  static void train(const hmd_planner::TrajectoryDataset& data,
                    hmd_planner::TrainingObjective& objective, const std::string& out,
                    int64_t steps) {
    hmd_planner::TrainerConfig config;
    config.steps = steps;
    config.batch = 64;
    config.learning_rate = 2e-3;
    config.ema_start = steps / 2;
    config.log_every = steps;
    config.checkpoint_every = steps;
    config.threads = 1;
    hmd_planner::Trainer(objective, data.normalizer(), config,
                         {"hopper", 11, 3, {"memory"}, "test", {}}, (root_ / out).string())
        .run(false);
  }

  static std::string basePath() { return (root_ / "d0.bag").string(); }

  // A settings file under the suite's folder; returns its path.
  static std::string writeSettings(const std::string& name, const std::string& text) {
    std::string path = (root_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  // What loadPteConfig refuses the file with; empty when it loads.
  static std::string loadError(const std::string& path) {
    try {
      loadPteConfig(path);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  }

  // The family's settings with a test-sized budget.
  static PteRunSpec spec(const std::string& out, const std::string& models = "models") {
    PteRunSpec s;
    s.scene = "hopper";
    s.base_bag = basePath();
    s.models_dir = (root_ / models).string();
    s.out_dir = (root_ / out).string();
    s.config = loadPteConfig(std::string(HMD_PTE_DIR) + "/config/locomotion-pte.yaml");
    s.config.rounds = 2;
    s.config.transitions = 0;
    s.config.stitches = 24;
    s.config.threads = 1;
    s.config.max_attempts_per_stitch = 400;
    s.config.stitch.batch = 64;
    // Round 2's T is round 1's 24 trajectories, not 1M transitions: a wider reach finds them.
    s.config.stitch.delta = 1.5;
    return s;
  }

  static fs::path root_;
  static std::vector<TrajectoryRecord>* base_;
};
fs::path PteSegmentsTest::root_;
std::vector<TrajectoryRecord>* PteSegmentsTest::base_ = nullptr;

const TrajectoryRecord& byId(const std::vector<TrajectoryRecord>& records, uint64_t id) {
  for (const auto& r : records) {
    if (r.id == id) return r;
  }
  throw std::out_of_range("no trajectory " + std::to_string(id));
}

}  // namespace

TEST_F(PteSegmentsTest, FamilySettingsFitTenStepSegments) {
  const PteConfig c = loadPteConfig(std::string(HMD_PTE_DIR) + "/config/locomotion-pte.yaml");
  EXPECT_EQ(c.strategy, Strategy::kExponential);
  EXPECT_EQ(c.rounds, 3);
  EXPECT_EQ(c.transitions, 1000000);
  EXPECT_TRUE(c.stitch.normalize_reach);
  EXPECT_LE(c.stitch.source_context + c.stitch.max_prefix + 2, kSegment);
  EXPECT_LT(c.stitch.min_bridge_index, kSegment);
  EXPECT_FALSE(c.stitch.clip_to_observation_bounds);  // hopper's committed rounds: as sampled
  EXPECT_FALSE(c.stitch.clip_to_state_box);
  EXPECT_TRUE(c.stitch.check_end_states);
  // Walker2d's own file: the family's settings, bridges projected onto the velocity clip and
  // the joints' ranges and judged between the data's own ends.
  const PteConfig walker = loadPteConfig(std::string(HMD_PTE_DIR) + "/config/walker2d-pte.yaml");
  EXPECT_TRUE(walker.stitch.clip_to_observation_bounds);
  EXPECT_TRUE(walker.stitch.clip_to_state_box);
  EXPECT_FALSE(walker.stitch.check_end_states);
  EXPECT_EQ(walker.rounds, 2);  // round 3 finds no reachable target for 92% of its sources
  PteConfig walker_unclipped = walker;
  walker_unclipped.stitch.clip_to_observation_bounds = false;
  walker_unclipped.stitch.clip_to_state_box = false;
  walker_unclipped.stitch.check_end_states = true;
  const auto emitted = [](const PteConfig& config) {
    YAML::Emitter out;
    emitConfig(out, config);
    return std::string(out.c_str());
  };
  EXPECT_EQ(emitted(walker_unclipped), emitted(c));
  EXPECT_NE(emitted(walker), emitted(c));  // a resumed run notices the setting changed
  // hopper's file judges bridges as walker2d's does; hopper-medium's pins the family's settings,
  // with which its committed rounds were made.
  const PteConfig hopper = loadPteConfig(std::string(HMD_PTE_DIR) + "/config/hopper-pte.yaml");
  EXPECT_TRUE(hopper.stitch.clip_to_state_box);
  EXPECT_FALSE(hopper.stitch.check_end_states);
  EXPECT_EQ(hopper.rounds, c.rounds);
  const PteConfig hopper_medium =
      loadPteConfig(std::string(HMD_PTE_DIR) + "/config/hopper-medium-pte.yaml");
  EXPECT_EQ(emitted(hopper_medium), emitted(c));
  // Kitchen's file: the same segment geometry, rounds the size of its 137k-transition pool.
  const PteConfig kitchen = loadPteConfig(std::string(HMD_PTE_DIR) + "/config/kitchen-pte.yaml");
  EXPECT_EQ(kitchen.strategy, Strategy::kExponential);
  EXPECT_EQ(kitchen.transitions, 137000);
  EXPECT_FALSE(kitchen.stitch.normalize_reach);  // noise-only spreads of untouched objects
  EXPECT_LE(kitchen.stitch.source_context + kitchen.stitch.max_prefix + 2, kSegment);
  EXPECT_LT(kitchen.stitch.min_bridge_index, kSegment);
}

TEST_F(PteSegmentsTest, ExponentialRoundsJoinSegmentsWithinTheStepBoundAndLabelRewards) {
  const PteRunSpec s = spec("exponential");
  const auto rounds = runPte(s);
  ASSERT_EQ(rounds.size(), 3U);
  const auto scene = hmd_sim::makeSceneAdapter("hopper");
  const std::vector<double> scale = spreadScale(*base_, scene->reachDims());
  const double allowed =
      BridgeCheck::largestStep(*base_, scene->reachDims(), scale) * s.config.stitch.step_margin;
  const BridgeCheck check(scene, allowed, scale);
  std::vector<TrajectoryRecord> previous = *base_;
  for (int r = 1; r <= 2; ++r) {
    const auto trajectories = hmd_sim::readDatasetBag(roundBagPath(s.out_dir, r));
    ASSERT_EQ(trajectories.size(), 24U) << "round " << r;
    // Exponential PTE: two trajectories of the previous round and a bridge, so the minimum
    // length doubles from the segments' 10.
    EXPECT_GE(rounds[static_cast<size_t>(r)].dataset.min_length, (2 * kSegment) << (r - 1));
    for (const auto& t : trajectories) {
      ASSERT_EQ(t.parent_ids.size(), 2U);
      const TrajectoryRecord& source = byId(previous, t.parent_ids[0]);
      const TrajectoryRecord& target = byId(previous, t.parent_ids[1]);
      EXPECT_FALSE(source.terminated) << "a fallen source was extended";
      EXPECT_EQ(t.terminated, target.terminated);
      // Joint limits, velocity clip, finiteness and the data's step bound hold from the source's
      // last state through the bridge to the target's first state.
      const int bridge = t.length() - source.length() - target.length() + 1;
      ASSERT_GE(bridge, 1);
      EXPECT_EQ(check.check(t.observations.data(), t.obs_dim, source.length() - 1,
                            source.length() + bridge),
                BridgeVerdict::kValid)
          << "trajectory " << t.id;
      // Source and target keep their recorded rewards; the bridge's come from the reward head
      // and lie in the data's range of rewards (the expert earns about 3 per step).
      EXPECT_TRUE(std::equal(source.rewards.begin(), source.rewards.end() - 1, t.rewards.begin()));
      EXPECT_TRUE(std::equal(target.rewards.begin(), target.rewards.end(),
                             t.rewards.end() - static_cast<long>(target.rewards.size())));
      for (int q = 0; q < bridge; ++q) {
        const float reward =
            t.rewards[static_cast<size_t>(source.length() - 1) + static_cast<size_t>(q)];
        EXPECT_TRUE(std::isfinite(reward));
        EXPECT_GT(reward, -1.0F);
        EXPECT_LT(reward, 6.0F);
      }
      EXPECT_TRUE(std::equal(target.observations.begin(), target.observations.end(),
                             t.observations.end() - static_cast<long>(target.observations.size())));
    }
    EXPECT_GT(rounds[static_cast<size_t>(r)].dataset.mean_return_per_step, 1.0);
    previous = trajectories;
  }
  EXPECT_TRUE(fs::exists(s.out_dir + "/round-02.yaml"));
  EXPECT_NEAR(loadRoundStats(roundStatsPath(s.out_dir, 2)).dataset.mean_return_per_step,
              rounds[2].dataset.mean_return_per_step, 1e-6);
}

TEST_F(PteSegmentsTest, BridgesProjectedOntoTheStateBoxStayInsideItAndNoneIsRefusedForItsStates) {
  PteRunSpec s = spec("state-box");
  s.config.rounds = 1;
  s.config.stitch.clip_to_state_box = true;
  s.config.stitch.check_end_states = false;
  const auto rounds = runPte(s);
  ASSERT_EQ(rounds.size(), 2U);
  // Joint angles and velocities clamped into the box that stateFits accepts and the data's own
  // ends taken as they are, so no bridge is refused for a state; steps may still refuse them.
  EXPECT_EQ(rounds[1].counts.wall, 0);
  const auto scene = hmd_sim::makeSceneAdapter("hopper");
  const hmd_sim::Bounds box = scene->stateBox();
  const auto trajectories = hmd_sim::readDatasetBag(roundBagPath(s.out_dir, 1));
  ASSERT_EQ(trajectories.size(), 24U);
  for (const auto& t : trajectories) {
    const TrajectoryRecord& source = byId(*base_, t.parent_ids[0]);
    const TrajectoryRecord& target = byId(*base_, t.parent_ids[1]);
    for (int q = source.length(); q < t.length() - target.length(); ++q) {
      const float* state = t.observationAt(q);
      for (int d = 0; d < t.obs_dim; ++d) {
        EXPECT_GE(state[d], static_cast<float>(box.low[d]))
            << "trajectory " << t.id << " dim " << d;
        EXPECT_LE(state[d], static_cast<float>(box.high[d]))
            << "trajectory " << t.id << " dim " << d;
      }
    }
  }
  // Both options are part of the run's settings: a resumed run notices either changed.
  const auto emitted = [](const PteConfig& config) {
    YAML::Emitter out;
    emitConfig(out, config);
    return std::string(out.c_str());
  };
  PteConfig unclipped = s.config;
  unclipped.stitch.clip_to_state_box = false;
  EXPECT_NE(emitted(s.config), emitted(unclipped));
  PteConfig ends_checked = s.config;
  ends_checked.stitch.check_end_states = true;
  EXPECT_NE(emitted(s.config), emitted(ends_checked));
  const PteConfig read = loadPteConfig(writeSettings(
      "state-box.yaml", "stitch: {clip_to_state_box: true, check_end_states: false}\n"));
  EXPECT_TRUE(read.stitch.clip_to_state_box);
  EXPECT_FALSE(read.stitch.check_end_states);
}

TEST_F(PteSegmentsTest, ReturnPerStepPlotIsWrittenPerRun) {
  const PteRunSpec s = spec("plotted");
  runPte(s);
  const auto scene = hmd_sim::makeSceneAdapter("hopper");
  const auto written = plotRun(s.out_dir, s.base_bag, *scene, "exponential");
  EXPECT_NE(std::find(written.begin(), written.end(), s.out_dir + "/return-per-step.png"),
            written.end());
  EXPECT_GT(fs::file_size(s.out_dir + "/return-per-step.png"), 1000U);
}

TEST_F(PteSegmentsTest, WithoutARewardHeadTheRunStopsNamingIt) {
  fs::create_directories(root_ / "no-reward");
  fs::copy(root_ / "models/stitcher", root_ / "no-reward/stitcher");
  fs::copy(root_ / "models/inverse_dynamics", root_ / "no-reward/inverse_dynamics");
  try {
    runPte(spec("no-reward-run", "no-reward"));
    FAIL() << "expected the missing reward head to be named";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reward head"), std::string::npos) << e.what();
  }
}

TEST_F(PteSegmentsTest, SettingsFilesRefuseUnknownAndInvalidFields) {
  const std::string unknown = loadError(writeSettings("unknown.yaml", "stitch: {deltaa: 1.0}\n"));
  EXPECT_NE(unknown.find("'deltaa'"), std::string::npos) << unknown;
  const std::string typed = loadError(writeSettings("typed.yaml", "rounds: many\n"));
  EXPECT_NE(typed.find("'rounds'"), std::string::npos) << typed;
  const std::string invalid = loadError(writeSettings("invalid.yaml", "stitch: {delta: -1}\n"));
  EXPECT_NE(invalid.find("delta"), std::string::npos) << invalid;
  const std::string strategy = loadError(writeSettings("strategy.yaml", "strategy: doubling\n"));
  EXPECT_NE(strategy.find("strategy"), std::string::npos) << strategy;
  EXPECT_NE(loadError((root_ / "absent.yaml").string()).find("absent.yaml"), std::string::npos);
}

TEST_F(PteSegmentsTest, SettingsFilesExtendAnotherFileAndOverrideOnlyWhatTheyName) {
  writeSettings("family.yaml",
                "strategy: exponential\nrounds: 3\ntransitions: 5000\n"
                "stitch: {delta: 0.7, steps: 12, normalize_reach: true}\n");
  const PteConfig scene = loadPteConfig(
      writeSettings("scene.yaml", "extends: family.yaml\nrounds: 2\nstitch: {batch: 64}\n"));
  EXPECT_EQ(scene.strategy, Strategy::kExponential);
  EXPECT_EQ(scene.rounds, 2);
  EXPECT_EQ(scene.transitions, 5000);
  EXPECT_EQ(scene.stitches, 0);  // the family's budget in transitions, not the default count
  EXPECT_DOUBLE_EQ(scene.stitch.delta, 0.7);
  EXPECT_EQ(scene.stitch.steps, 12);
  EXPECT_TRUE(scene.stitch.normalize_reach);
  EXPECT_EQ(scene.stitch.batch, 64);
  const std::string absent =
      loadError(writeSettings("orphan.yaml", "extends: no-such-family.yaml\n"));
  EXPECT_NE(absent.find("'extends'"), std::string::npos) << absent;
  EXPECT_NE(absent.find("no-such-family.yaml"), std::string::npos) << absent;
  const std::string cycle = loadError(writeSettings("self.yaml", "extends: self.yaml\n"));
  EXPECT_NE(cycle.find("'extends'"), std::string::npos) << cycle;
  const std::string typed =
      loadError(writeSettings("typed-extends.yaml", "extends: [family.yaml]\n"));
  EXPECT_NE(typed.find("'extends'"), std::string::npos) << typed;
  // The base's own fields are checked with the base's name.
  writeSettings("bad-family.yaml", "stitch: {deltaa: 1.0}\n");
  const std::string base = loadError(writeSettings("child.yaml", "extends: bad-family.yaml\n"));
  EXPECT_NE(base.find("bad-family.yaml"), std::string::npos) << base;
}
