#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hmd_planner/control/action_controllers.h"
#include "hmd_planner/evaluation/episode_journal.h"
#include "hmd_planner/evaluation/evaluation.h"
#include "hmd_planner/planning/recursive_planner.h"
#include "hmd_planner/rl/policy_collector.h"
#include "hmd_planner/training/trainer.h"
#include "hmd_planner/training/value_objective.h"
#include "hmd_sim/scene_registry.h"

namespace fs = std::filesystem;
using namespace hmd_planner;

namespace {

TrainerConfig quickTrainer(int64_t steps, int64_t batch) {
  TrainerConfig c;
  c.steps = steps;
  c.batch = batch;
  c.learning_rate = 1e-3;
  c.ema_start = 10;
  c.ema_every = 1;
  c.ema_decay = 0.9;
  c.log_every = 100;
  c.checkpoint_every = steps;
  c.threads = 1;
  return c;
}

Eigen::MatrixXd observationsOf(const hmd_sim::TrajectoryRecord& record) {
  Eigen::MatrixXd rows(record.length(), record.obs_dim);
  for (int t = 0; t < record.length(); ++t) {
    rows.row(t) =
        Eigen::Map<const Eigen::VectorXf>(record.observationAt(t), record.obs_dim).cast<double>();
  }
  return rows;
}

// Hopper data from the committed expert actor (sampled actions, as D4RL collected), an
// inverse-dynamics head trained on it, and a tiny guided Diffuser: trained once for the suite.
class LocomotionControlTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("hmd_locomotion_control_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    PolicyCollectConfig collect;
    collect.scene = "hopper";
    collect.actor_file = std::string(HMD_SOURCE_DIR) + "/models/policies/hopper-expert/actor.pt";
    collect.transitions = 15000;
    collect.seed = 11;
    collect.threads = 1;
    records_ = new std::vector<hmd_sim::TrajectoryRecord>(collectPolicyEpisodes(collect));
    records_->pop_back();  // cut at the transition count
    held_out_ = records_->back();
    records_->pop_back();
    const TrajectoryDataset dataset(*records_, Normalizer::Kind::kLimits);
    const Provenance provenance{"hopper", dataset.obsDim(), dataset.actionDim(), {}, "test"};
    HeadObjective idm(dataset, HeadObjective::Head::kInverseDynamics, {256, 256}, 1);
    Trainer(idm, dataset.normalizer(), quickTrainer(3000, 256), provenance,
            (dir_ / "inverse_dynamics").string())
        .run(false);
    HeadObjective reward(dataset, HeadObjective::Head::kReward, {256, 256}, 2);
    Trainer(reward, dataset.normalizer(), quickTrainer(1500, 256), provenance,
            (dir_ / "reward").string())
        .run(false);
    DiffusionObjective diffusion(dataset, UNetConfig{14, 16, {1, 2}, 5, 0},
                                 DiffusionConfig{20, false, false, 3, 10.0},
                                 {{0, WindowSpec{8, 1, true}}}, ConditionMode::kStart, 4);
    Trainer(diffusion, dataset.normalizer(), quickTrainer(30, 64), provenance,
            (dir_ / "diffusion").string())
        .run(false);
    ValueConfig value;
    value.transition_dim = 14;
    value.horizon = 8;
    value.base_dim = 16;
    value.dim_mults = {1, 2};
    ValueObjective value_objective(dataset, value, 20, ValueTargetConfig{}, 3);
    Trainer(value_objective, dataset.normalizer(), quickTrainer(30, 64), provenance,
            (dir_ / "value").string())
        .run(false);
  }
  static void TearDownTestSuite() {
    delete records_;
    records_ = nullptr;
    fs::remove_all(dir_);
  }

  static std::unique_ptr<FlatPlanner> planner(bool with_value, bool with_idm) {
    std::optional<ValueModel> value;
    if (with_value) value = loadValueModel((dir_ / "value").string());
    std::optional<HeadModel> idm;
    if (with_idm) idm = loadHeadModel((dir_ / "inverse_dynamics").string(), "inverse_dynamics");
    return std::make_unique<FlatPlanner>(
        hmd_sim::makeSceneAdapter("hopper"), loadDiffusionModel((dir_ / "diffusion").string()),
        SamplerSettings{"ddim", 4, 0.0}, 2, std::move(value), GuideSettings{}, std::move(idm));
  }

  static fs::path dir_;
  static std::vector<hmd_sim::TrajectoryRecord>* records_;
  static hmd_sim::TrajectoryRecord held_out_;
};

fs::path LocomotionControlTest::dir_;
std::vector<hmd_sim::TrajectoryRecord>* LocomotionControlTest::records_ = nullptr;
hmd_sim::TrajectoryRecord LocomotionControlTest::held_out_;

}  // namespace

// Closing the loop on the observed state keeps the real Hopper on a held-out expert trajectory:
// the executed states stay within a tolerance of the planned ones for 100 steps (a head that
// learned nothing leaves the trajectory within a few steps and falls).
TEST_F(LocomotionControlTest, InverseDynamicsControllerTracksAHeldOutExpertTrajectory) {
  ASSERT_GE(held_out_.length(), 120);
  const HeadModel head = loadHeadModel((dir_ / "inverse_dynamics").string(), "inverse_dynamics");
  const auto scene = hmd_sim::makeSceneAdapter("hopper");
  const auto env = scene->makeEnv();
  const Eigen::MatrixXd expert = observationsOf(held_out_);
  InverseDynamicsController controller(head, env->obsDim(), env->actionBounds());
  PlanResult plan;
  plan.dense = expert.topRows(101);
  controller.follow(plan);
  env->reset(hmd_sim::ResetRequest{0, std::nullopt, std::nullopt});
  const Eigen::VectorXd start_state =
      Eigen::Map<const Eigen::VectorXf>(held_out_.stateAt(0), held_out_.state_dim).cast<double>();
  env->setState(start_state);
  // The observation scale: per-dimension spread of the expert's own states.
  const Eigen::VectorXd spread =
      ((expert.rowwise() - expert.colwise().mean()).array().square().colwise().mean().sqrt())
          .matrix()
          .transpose()
          .cwiseMax(1e-3);
  double worst = 0.0;
  for (int t = 0; t < 100; ++t) {
    const hmd_sim::StepResult step = env->step(controller.action(env->observation(), t));
    ASSERT_FALSE(step.terminated) << "fell at step " << t;
    const double error =
        ((step.observation - expert.row(t + 1).transpose()).array() / spread.array()).abs().mean();
    worst = std::max(worst, error);
  }
  std::printf("largest mean per-dimension tracking error: %.3f of the expert's spread\n", worst);
  EXPECT_LT(worst, 0.2) << "mean per-dimension error in units of the expert's spread";
  EXPECT_THROW(controller.action(env->observation(), 100), std::out_of_range);
}

// The reward head labels PTE's bridges: on a held-out expert episode it explains most of the
// reward's variance (Hopper's reward is forward speed + a healthy bonus - control cost).
TEST_F(LocomotionControlTest, RewardHeadPredictsHeldOutRewards) {
  const HeadModel head = loadHeadModel((dir_ / "reward").string(), "reward");
  const int n = held_out_.length();
  const Eigen::MatrixXd states = observationsOf(held_out_);
  const Eigen::MatrixXd actions =
      Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          held_out_.actions.data(), n, held_out_.action_dim)
          .cast<double>();
  const Eigen::VectorXd truth =
      Eigen::Map<const Eigen::VectorXf>(held_out_.rewards.data(), n).cast<double>();
  const Eigen::VectorXd predicted = inferRewards(head, states, actions);
  ASSERT_EQ(predicted.size(), n);
  const double sse = (predicted - truth).squaredNorm();
  const double sst = (truth.array() - truth.mean()).square().sum();
  std::printf("reward head on a held-out expert episode: R^2 %.3f\n", 1.0 - sse / sst);
  EXPECT_GT(1.0 - sse / sst, 0.8);
  EXPECT_THROW(inferRewards(head, states, actions.leftCols(2)), std::invalid_argument);
}

TEST_F(LocomotionControlTest, PlanActionControllerClipsToTheSceneAndRefusesPastThePlan) {
  const auto env = hmd_sim::makeSceneAdapter("hopper")->makeEnv();
  PlanActionController controller(env->actionBounds());
  PlanResult plan;
  plan.actions = Eigen::MatrixXd::Zero(3, 3);
  plan.actions.row(1) << 2.0, -3.0, 0.25;
  controller.follow(plan);
  const Eigen::VectorXd observation = Eigen::VectorXd::Zero(11);
  EXPECT_EQ(controller.action(observation, 0), Eigen::VectorXd::Zero(3));
  const Eigen::Vector3d clipped(1.0, -1.0, 0.25);
  EXPECT_EQ(controller.action(observation, 1), Eigen::VectorXd(clipped));
  try {
    controller.action(observation, 3);
    FAIL();
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("replan_every"), std::string::npos) << e.what();
  }
  plan.actions = Eigen::MatrixXd::Zero(3, 2);
  EXPECT_THROW(controller.follow(plan), std::invalid_argument);
}

// The return protocol: seeded resets, a decision every step, episodes until the scene
// terminates them or 1000 steps, the normalised return as the score, and the JSON naming it.
TEST_F(LocomotionControlTest, ReturnEvaluationReplansEveryStepUntilTheEpisodeEnds) {
  const auto guided = planner(true, true);
  EvalConfig config;
  config.seeds = 2;
  config.threads = 2;
  for (const char* controller : {"actions", "idm"}) {
    config.controller = controller;
    const EvalSummary summary = evaluate(*guided, config);
    EXPECT_EQ(summary.task, "return");
    EXPECT_EQ(summary.protocol.replan_every, 1);
    EXPECT_EQ(summary.protocol.controller, controller);
    ASSERT_EQ(summary.episodes.size(), 2U);
    for (const EpisodeResult& e : summary.episodes) {
      EXPECT_GT(e.steps, 0);
      EXPECT_TRUE(e.terminated || e.steps == 1000) << e.steps;
      EXPECT_EQ(e.executed.rows(), e.steps + 1);
      EXPECT_EQ(e.planned.rows(), e.steps + 1);
      EXPECT_EQ(e.replans, e.steps - 1);
      EXPECT_NEAR(e.score, guided->scene().referenceScores().normalize(e.episode_return), 1e-9);
    }
    // The same seeds give the same episodes.
    const EvalSummary again = evaluate(*guided, config);
    EXPECT_EQ(again.episodes[0].executed, summary.episodes[0].executed);
    const std::string json = toJson(summary);
    for (const char* key : {"\"survival_rate\"", "\"mean_steps\"", "\"terminated\"",
                            "\"controller\": \"", "\"replan_every\": 1"}) {
      EXPECT_NE(json.find(key), std::string::npos) << key;
    }
    // The trajectory file: a header, then the start and one row per step, executed then planned.
    const EpisodeResult& first = summary.episodes[0];
    std::istringstream csv(toTrajectoryCsv(first));
    std::string line;
    std::vector<std::vector<std::string>> rows;
    while (std::getline(csv, line)) {
      std::vector<std::string> cells;
      std::istringstream fields(line);
      for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
      rows.push_back(cells);
    }
    const auto columns = static_cast<size_t>(1 + 2 * first.executed.cols());
    ASSERT_EQ(rows.size(), static_cast<size_t>(first.steps + 2));
    EXPECT_EQ(rows[0].size(), columns);
    EXPECT_EQ(rows[0][1], "executed_0");
    EXPECT_EQ(rows[0][1 + first.executed.cols()], "planned_0");
    const auto last = static_cast<size_t>(first.steps);
    ASSERT_EQ(rows[last + 1].size(), columns);
    EXPECT_EQ(rows[last + 1][0], std::to_string(first.steps));
    EXPECT_NEAR(std::stod(rows[last + 1][1]), first.executed(first.steps, 0), 1e-5);
    EXPECT_NEAR(std::stod(rows[last + 1][columns - 1]),
                first.planned(first.steps, first.executed.cols() - 1), 1e-5);
    EpisodeResult mismatched = first;
    mismatched.planned.conservativeResize(2, Eigen::NoChange);
    EXPECT_THROW(toTrajectoryCsv(mismatched), std::invalid_argument);
  }
}

// A killed evaluation resumes: the journal holds each finished episode as it ends, a run with
// it skips those seeds and gives the summary one uninterrupted run gives, a torn last line
// reruns its episode, and another protocol's journal is moved aside, not read or deleted.
TEST_F(LocomotionControlTest, AnEvaluationResumesFromItsJournalAtTheSeedsItHadNotFinished) {
  const auto guided = planner(true, true);
  EvalConfig config;
  config.seeds = 3;
  config.threads = 1;
  const fs::path path = dir_ / "eval.json.episodes";
  fs::remove(path);
  fs::remove(fs::path(path.string() + ".stale"));
  EvalSummary whole;
  {
    EpisodeJournal journal(path.string(), "protocol A");
    whole = evaluate(*guided, config, {}, &journal);
    EXPECT_EQ(journal.finished().size(), 3U);
  }
  std::vector<std::string> lines;
  {
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  ASSERT_EQ(lines.size(), 4U);  // the identity, then one line per episode
  EXPECT_EQ(lines[0], "hmd_eval episodes/1 protocol A");
  {
    // Killed while writing the third episode's line.
    std::ofstream out(path, std::ios::trunc);
    out << lines[0] << "\n"
        << lines[1] << "\n"
        << lines[2] << "\n"
        << lines[3].substr(0, lines[3].size() / 2);
  }
  EpisodeJournal journal(path.string(), "protocol A");
  EXPECT_FALSE(journal.setAside());
  ASSERT_EQ(journal.finished().size(), 2U);
  std::vector<int> progress;
  const EvalSummary resumed = evaluate(
      *guided, config, [&](int done) { progress.push_back(done); }, &journal);
  EXPECT_EQ(progress, (std::vector<int>{2, 3}));
  ASSERT_EQ(resumed.episodes.size(), 3U);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(resumed.episodes[i].seed, whole.episodes[i].seed);
    EXPECT_EQ(resumed.episodes[i].score, whole.episodes[i].score) << i;
    EXPECT_EQ(resumed.episodes[i].episode_return, whole.episodes[i].episode_return) << i;
    EXPECT_EQ(resumed.episodes[i].steps, whole.episodes[i].steps) << i;
    EXPECT_EQ(resumed.episodes[i].terminated, whole.episodes[i].terminated) << i;
    EXPECT_EQ(resumed.episodes[i].replans, whole.episodes[i].replans) << i;
  }
  // Seeds 0 and 1 came from the journal (no states kept), seed 2 ran again.
  EXPECT_EQ(resumed.episodes[0].executed.rows(), 0);
  EXPECT_EQ(resumed.episodes[1].executed.rows(), 0);
  EXPECT_EQ(resumed.episodes[2].executed.rows(), resumed.episodes[2].steps + 1);
  EXPECT_EQ(resumed.mean, whole.mean);
  EXPECT_EQ(resumed.stderr_, whole.stderr_);
  EXPECT_EQ(resumed.survival_rate, whole.survival_rate);
  EXPECT_EQ(resumed.mean_steps, whole.mean_steps);

  EpisodeJournal other(path.string(), "protocol B");
  EXPECT_TRUE(other.setAside());
  EXPECT_TRUE(other.finished().empty());
  EXPECT_TRUE(fs::exists(path.string() + ".stale"));
  std::ifstream stale(path.string() + ".stale");
  std::string stale_header;
  std::getline(stale, stale_header);
  EXPECT_EQ(stale_header, "hmd_eval episodes/1 protocol A");

  {
    std::ofstream out(path, std::ios::trunc);
    out << "hmd_eval episodes/1 protocol B\n" << lines[1] << "\nnot an episode\n";
  }
  try {
    EpisodeJournal broken(path.string(), "protocol B");
    FAIL() << "a malformed line was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST_F(LocomotionControlTest, ReturnEvaluationRefusesWhatItCannotRunNamingTheField) {
  auto expectRefusal = [](Planner& p, const EvalConfig& config, const std::string& field) {
    try {
      evaluate(p, config);
      FAIL() << "expected a refusal naming " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  EvalConfig config;
  config.seeds = 1;
  const auto goal_only = planner(false, false);
  expectRefusal(*goal_only, config, "field 'value'");
  const auto without_idm = planner(true, false);
  config.controller = "idm";
  expectRefusal(*without_idm, config, "'inverse_dynamics'");
  config.controller = "pd";
  expectRefusal(*without_idm, config, "controller");
  config.controller = "actions";
  config.replan_every = 0;
  expectRefusal(*without_idm, config, "replan_every");
  config.replan_every = 1;
  config.task = "single";
  expectRefusal(*without_idm, config, "task");
}
