#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hmd_planner/planning/model_files.h"
#include "hmd_planner/planning/trained_models.h"
#include "hmd_planner/training/plan_validity.h"
#include "hmd_planner/training/trainer.h"
#include "hmd_planner/training/training_recipe.h"
#include "hmd_sim/dataset_bag.h"
#include "hmd_sim/scene_registry.h"

namespace fs = std::filesystem;
using namespace hmd_planner;

namespace {

class TrainerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hmd_trainer_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    records_ = hmd_sim::makeSceneAdapter("maze2d-umaze")->collectDemonstrations(3000, 0, 2);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::unique_ptr<DiffusionObjective> objective(const TrajectoryDataset& dataset) const {
    return std::make_unique<DiffusionObjective>(
        dataset, UNetConfig{6, 16, {1, 2}, 5, 0}, DiffusionConfig{10, false, true, 2, 1.0},
        std::vector<LevelWindow>{{0, WindowSpec{8, 1, true}}}, ConditionMode::kStartGoal, 3);
  }

  static TrainerConfig config(int64_t steps) {
    TrainerConfig c;
    c.steps = steps;
    c.batch = 8;
    c.learning_rate = 1e-3;
    c.ema_start = 4;
    c.ema_every = 2;
    c.log_every = 1;
    c.checkpoint_every = 5;
    c.grad_clip = 1.0;
    c.seed = 4;
    return c;
  }

  Provenance provenance() const { return {"maze2d-umaze", 4, 2, {"memory"}, "test"}; }

  //! Trains `config(steps)` in `name` from scratch, or `first_steps` then, in a new trainer as a
  //! new process would, resumes with `resumed`; returns the log of the last trainer.
  std::vector<TrainLogRow> train(const TrajectoryDataset& dataset, const std::string& name,
                                 int64_t first_steps, const TrainerConfig& resumed) const {
    auto first_objective = objective(dataset);
    Trainer first(*first_objective, dataset.normalizer(), config(first_steps), provenance(),
                  (dir_ / name).string());
    first.run(false);
    if (first_steps >= resumed.steps) return first.log();
    auto second_objective = objective(dataset);
    Trainer second(*second_objective, dataset.normalizer(), resumed, provenance(),
                   (dir_ / name).string());
    second.run(true);
    return second.log();
  }

  fs::path dir_;
  std::vector<hmd_sim::TrajectoryRecord> records_;
};

}  // namespace

TEST_F(TrainerTest, ResumeContinuesTheSameLossCurve) {
  const TrajectoryDataset dataset(records_, Normalizer::Kind::kLimits);
  const auto straight = train(dataset, "straight", 20, config(20));
  const auto split = train(dataset, "split", 10, config(20));
  ASSERT_EQ(split.size(), straight.size());
  for (size_t i = 0; i < straight.size(); ++i) {
    EXPECT_EQ(split[i].step, straight[i].step);
    EXPECT_DOUBLE_EQ(split[i].loss, straight[i].loss) << "step " << i + 1;
  }
  EXPECT_TRUE(fs::exists(dir_ / "split" / "train_log.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "split" / "checkpoint.tmp"));
}

// A fine-tune resumes a checkpoint with a lower learning rate in its recipe; the optimizer state
// LibTorch saves must not bring the old rate back.
TEST_F(TrainerTest, ResumeTakesTheRecipesLearningRateNotTheCheckpoints) {
  const TrajectoryDataset dataset(records_, Normalizer::Kind::kLimits);
  const auto straight = train(dataset, "straight", 20, config(20));
  TrainerConfig lower = config(20);
  lower.learning_rate = 1e-5;
  const auto fine_tune = train(dataset, "fine_tune", 10, lower);
  ASSERT_EQ(fine_tune.size(), straight.size());
  for (size_t i = 0; i < 10; ++i) EXPECT_DOUBLE_EQ(fine_tune[i].loss, straight[i].loss);
  // Step 11 samples the same batch from the same weights; from step 12 on the weights differ.
  int differing = 0;
  for (size_t i = 11; i < 20; ++i) differing += fine_tune[i].loss != straight[i].loss;
  EXPECT_EQ(differing, 9);
}

TEST_F(TrainerTest, ExportedModelLoadsAndSamplesLikeTheTrainedEma) {
  const TrajectoryDataset dataset(records_, Normalizer::Kind::kLimits);
  auto obj = objective(dataset);
  Trainer trainer(*obj, dataset.normalizer(), config(6), provenance(), dir_.string());
  trainer.run(false);
  const DiffusionModel a = loadDiffusionModel(dir_.string());
  const DiffusionModel b = loadDiffusionModel(dir_.string());
  EXPECT_EQ(a.header.scene, "maze2d-umaze");
  ASSERT_EQ(a.levels.size(), 1U);
  EXPECT_EQ(a.levels[0].window.horizon, 8);
  Inpainting c(2, 8, 6);
  c.set(0, 2, torch::zeros({4}));
  auto g1 = makeGenerator(1);
  auto g2 = makeGenerator(1);
  EXPECT_TRUE(torch::equal(a.diffusion->sampleDdim(c, {}, 5, 0.0, g1),
                           b.diffusion->sampleDdim(c, {}, 5, 0.0, g2)));
}

TEST_F(TrainerTest, ResumeWithoutCheckpointFailsClearly) {
  const TrajectoryDataset dataset(records_, Normalizer::Kind::kLimits);
  auto obj = objective(dataset);
  Trainer trainer(*obj, dataset.normalizer(), config(3), provenance(), (dir_ / "none").string());
  try {
    trainer.run(true);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("no checkpoint"), std::string::npos) << e.what();
  }
}

// A stage of training continues a committed model (float16 weights, no checkpoint): the step
// count, logs and weights carry over, Adam starts again, and the provenance says where.
TEST_F(TrainerTest, StartFromModelContinuesAStoredModelAndRecordsTheRestart) {
  const TrajectoryDataset dataset(records_, Normalizer::Kind::kLimits);
  auto first_objective = objective(dataset);
  Trainer first(*first_objective, dataset.normalizer(), config(10), provenance(),
                (dir_ / "stage1").string());
  first.run(false);
  // The committed copy: float16 parameters, config and log, no checkpoint.
  fs::create_directories(dir_ / "committed");
  for (const char* file : {"config.yaml", "train_log.csv"}) {
    fs::copy_file(dir_ / "stage1" / file, dir_ / "committed" / file);
  }
  const DiffusionModel stored = loadDiffusionModel((dir_ / "stage1").string());
  TemporalUNet half = stored.diffusion->model();
  for (auto& p : half->parameters()) p.set_data(p.to(torch::kFloat16));
  saveWeights(*half, (dir_ / "committed" / "weights.pt").string());
  for (auto& p : half->parameters()) p.set_data(p.to(torch::kFloat32));

  auto second_objective = objective(dataset);
  Trainer second(*second_objective, dataset.normalizer(), config(20), provenance(),
                 (dir_ / "stage2").string());
  second.startFromModel((dir_ / "committed").string());
  EXPECT_EQ(second.step(), 10);
  ASSERT_EQ(second.log().size(), first.log().size());
  EXPECT_NEAR(second.log().back().loss, first.log().back().loss, 1e-5);  // train_log.csv's digits
  second.exportModel();
  const DiffusionModel restarted = loadDiffusionModel((dir_ / "stage2").string());
  const auto a = stored.diffusion->model()->parameters();
  const auto b = restarted.diffusion->model()->parameters();
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(torch::allclose(a[i], b[i], 1e-3, 1e-4)) << "parameter " << i;
  }
  second.run(false);
  EXPECT_EQ(second.step(), 20);
  EXPECT_EQ(second.log().size(), 20U);
  auto restarts = [&](const std::string& name) {
    const YAML::Node config = YAML::LoadFile((dir_ / name / "config.yaml").string());
    return config["provenance"]["restarted_from_weights_at"].as<std::vector<int64_t>>();
  };
  EXPECT_EQ(restarts("stage2"), std::vector<int64_t>{10});
  // Resuming the restarted run's checkpoint keeps the record.
  auto third_objective = objective(dataset);
  Trainer third(*third_objective, dataset.normalizer(), config(25), provenance(),
                (dir_ / "stage2").string());
  third.run(true);
  EXPECT_EQ(restarts("stage2"), std::vector<int64_t>{10});
}

TEST_F(TrainerTest, StartFromModelRefusesAnotherKindOrAModelAlreadyAtTheRunsSteps) {
  const TrajectoryDataset dataset(records_, Normalizer::Kind::kLimits);
  auto first_objective = objective(dataset);
  Trainer first(*first_objective, dataset.normalizer(), config(10), provenance(),
                (dir_ / "done").string());
  first.run(false);
  auto expect_refusal = [&](const TrainerConfig& c, const std::string& kind_in_file,
                            const std::string& expected) {
    const YAML::Node config = YAML::LoadFile((dir_ / "done" / "config.yaml").string());
    YAML::Node edited = YAML::Clone(config);
    edited["kind"] = kind_in_file;
    fs::create_directories(dir_ / "edited");
    std::ofstream(dir_ / "edited" / "config.yaml") << edited;
    fs::copy_file(dir_ / "done" / "weights.pt", dir_ / "edited" / "weights.pt",
                  fs::copy_options::overwrite_existing);
    auto obj = objective(dataset);
    Trainer trainer(*obj, dataset.normalizer(), c, provenance(), (dir_ / "next").string());
    try {
      trainer.startFromModel((dir_ / "edited").string());
      FAIL() << "expected a refusal naming " << expected;
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  expect_refusal(config(20), "inverse_dynamics", "field 'kind' is 'inverse_dynamics'");
  expect_refusal(config(10), "diffusion", "provenance.steps is 10");
}

TEST_F(TrainerTest, InverseDynamicsHeadLearnsTheExpertsActions) {
  const TrajectoryDataset dataset(records_, Normalizer::Kind::kLimits);
  HeadObjective head(dataset, HeadObjective::Head::kInverseDynamics, {64, 64}, 0);
  auto gen = makeGenerator(0);
  const double before = head.loss(256, gen).item<double>();
  auto c = config(300);
  c.batch = 64;
  c.log_every = 300;
  c.checkpoint_every = 300;
  Trainer trainer(head, dataset.normalizer(), c, provenance(), (dir_ / "inv").string());
  trainer.run(false);
  const double after = head.loss(256, gen).item<double>();
  std::printf("inverse dynamics MSE (normalised actions): %.4f -> %.4f\n", before, after);
  EXPECT_LT(after, 0.5 * before);
  const HeadModel loaded = loadHeadModel((dir_ / "inv").string(), "inverse_dynamics");
  EXPECT_EQ(loaded.mlp->config().input_dim, 8);
  EXPECT_THROW(loadHeadModel((dir_ / "inv").string(), "reward"), ModelError);
}

TEST_F(TrainerTest, ProbeRunsAtEveryCheckpointLeavesTrainingUnchangedAndSurvivesResume) {
  const TrajectoryDataset dataset(records_, Normalizer::Kind::kLimits);
  auto plain_objective = objective(dataset);
  Trainer plain(*plain_objective, dataset.normalizer(), config(20), provenance(),
                (dir_ / "plain").string());
  plain.run(false);

  int calls = 0;
  const TrainingProbe probe = [&](const std::shared_ptr<torch::nn::Module>& ema) {
    EXPECT_TRUE(ema != nullptr);
    torch::randn({4});  // a probe that draws from the global generator must not matter
    return 0.25 * (++calls % 4);
  };
  auto first_objective = objective(dataset);
  Trainer first(*first_objective, dataset.normalizer(), config(10), provenance(),
                (dir_ / "probed").string());
  first.setProbe(probe);
  first.run(false);
  auto second_objective = objective(dataset);
  Trainer second(*second_objective, dataset.normalizer(), config(20), provenance(),
                 (dir_ / "probed").string());
  second.setProbe(probe);
  second.run(true);

  ASSERT_EQ(second.log().size(), plain.log().size());
  for (size_t i = 0; i < plain.log().size(); ++i) {
    EXPECT_DOUBLE_EQ(second.log()[i].loss, plain.log()[i].loss) << "step " << i + 1;
  }
  ASSERT_EQ(second.validity().size(), 4U);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(second.validity()[i].step, static_cast<int64_t>(5 * (i + 1)));
    EXPECT_DOUBLE_EQ(second.validity()[i].valid_share, 0.25 * ((i + 1) % 4));
  }
  std::ifstream csv(dir_ / "probed" / "plan_validity.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "step,valid_share,probe_seconds");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 4);
  EXPECT_FALSE(fs::exists(dir_ / "plain" / "plan_validity.csv"));
}

TEST_F(TrainerTest, PlanValidityProbeSamplesHeldOutPairsDeterministically) {
  const TrajectoryDataset dataset(records_, Normalizer::Kind::kLimits);
  PlanValidityConfig config;
  config.layout = LevelLayout{{1, 2, 4}, 6, 8};
  config.pairs = 6;
  config.steps = 3;
  const PlanValidityProbe probe(
      hmd_sim::makeSceneAdapter("maze2d-umaze"), config,
      ModelHeader{"memory", "diffusion", "maze2d-umaze", 4, 2, dataset.normalizer()},
      DiffusionConfig{10, false, true, 0, 1.0});
  torch::manual_seed(0);
  TemporalUNet net(UNetConfig{4, 16, {1, 2}, 5, 3});
  const double share = probe.measure(net.ptr());
  EXPECT_GE(share, 0.0);
  EXPECT_LE(share, 1.0);
  EXPECT_DOUBLE_EQ(probe.measure(net.ptr()), share);
  EXPECT_THROW(probe.measure(std::make_shared<torch::nn::LinearImpl>(2, 2)), std::invalid_argument);
  TemporalUNet flat(UNetConfig{4, 16, {1, 2}, 5, 0});
  EXPECT_THROW(probe.measure(flat.ptr()), std::invalid_argument);
  config.pairs = 0;
  EXPECT_THROW(config.validate(), std::invalid_argument);
}

TEST_F(TrainerTest, MixedLevelBatchesDrawEveryLevelInEveryBatch) {
  const TrajectoryDataset dataset(records_, Normalizer::Kind::kLimits);
  const std::vector<LevelWindow> levels{{1, WindowSpec{8, 1, false}, {{0, 7}}},
                                        {2, WindowSpec{8, 2, false}, {{0, 7}}},
                                        {3, WindowSpec{8, 4, false}, {{0, 7}}}};
  auto samplers_drawn = [&](bool mixed) {
    DiffusionObjective objective(dataset, UNetConfig{4, 16, {1, 2}, 5, 3},
                                 DiffusionConfig{10, false, true, 0, 1.0}, levels,
                                 ConditionMode::kStartGoal, 3, mixed);
    auto lines = [](const std::string& state) {
      std::vector<std::string> out;
      std::istringstream in(state);
      for (std::string line; std::getline(in, line);) out.push_back(line);
      return out;
    };
    const auto before = lines(objective.samplerState());
    auto generator = makeGenerator(5);
    const torch::Tensor loss = objective.loss(7, generator);
    EXPECT_TRUE(std::isfinite(loss.item<double>()));
    const auto after = lines(objective.samplerState());
    EXPECT_EQ(after.size(), levels.size() + 1);  // the level draw, then one line per level
    int drawn = 0;
    for (size_t i = 1; i < after.size(); ++i) drawn += after[i] != before[i] ? 1 : 0;
    return drawn;
  };
  EXPECT_EQ(samplers_drawn(true), 3);
  EXPECT_EQ(samplers_drawn(false), 1);
}

TEST_F(TrainerTest, LevelWindowReportCountsTheTrajectoriesEachLevelDrawsFromAndWarnsOnFew) {
  const TrajectoryDataset dataset(records_, Normalizer::Kind::kLimits);
  // A dense window every trajectory holds, and a jumpy one only the longest trajectory holds.
  const int longest = dataset.maxLength();
  const int jumpy_stride = (longest - 1) / 7;
  const std::vector<LevelWindow> levels{{1, WindowSpec{8, 1, false}, {{0, 7}}},
                                        {2, WindowSpec{8, jumpy_stride, false}, {{0, 7}}}};
  const DiffusionObjective objective(dataset, UNetConfig{4, 16, {1, 2}, 5, 2},
                                     DiffusionConfig{10, false, true, 0, 1.0}, levels,
                                     ConditionMode::kStartGoal, 3);
  int64_t dense_holding = 0;
  int64_t jumpy_holding = 0;
  for (int64_t i = 0; i < dataset.trajectories(); ++i) {
    dense_holding += dataset.length(i) >= 8 ? 1 : 0;
    jumpy_holding += dataset.length(i) >= 7 * jumpy_stride + 1 ? 1 : 0;
  }
  EXPECT_EQ(objective.trajectoriesHoldingWindows(0), dense_holding);
  EXPECT_EQ(objective.trajectoriesHoldingWindows(1), jumpy_holding);
  ASSERT_GE(jumpy_holding, 1);
  ASSERT_LT(jumpy_holding, kFewWindowTrajectories);

  const auto report = levelWindowReport(objective);
  const std::string total = " of " + std::to_string(dataset.trajectories()) + " trajectories";
  ASSERT_EQ(report.size(), dense_holding < kFewWindowTrajectories ? 4U : 3U);
  EXPECT_NE(report[0].find("level 1 (8 states x stride 1, 8 steps): " +
                           std::to_string(objective.validWindows(0)) + " window starts in " +
                           std::to_string(dense_holding) + total),
            std::string::npos)
      << report[0];
  const std::string& jumpy = report[report.size() - 2];
  EXPECT_EQ(jumpy.rfind("level 2 (8 states x stride " + std::to_string(jumpy_stride), 0), 0U)
      << jumpy;
  EXPECT_NE(jumpy.find(std::to_string(jumpy_holding) + total), std::string::npos) << jumpy;
  EXPECT_EQ(report.back().rfind("warning: level 2", 0), 0U) << report.back();

  // Padding the jumpy window's last 3 states lets every trajectory of 4 * stride + 1 steps hold it.
  WindowSpec padded{8, jumpy_stride, false};
  padded.pad_end = 3;
  const DiffusionObjective padded_objective(
      dataset, UNetConfig{4, 16, {1, 2}, 5, 2}, DiffusionConfig{10, false, true, 0, 1.0},
      {{1, WindowSpec{8, 1, false}, {{0, 7}}}, {2, padded, {{0, 7}}}}, ConditionMode::kStartGoal,
      3);
  int64_t padded_holding = 0;
  for (int64_t i = 0; i < dataset.trajectories(); ++i) {
    padded_holding += dataset.length(i) >= 4 * jumpy_stride + 1 ? 1 : 0;
  }
  EXPECT_EQ(padded_objective.trajectoriesHoldingWindows(1), padded_holding);
  EXPECT_GT(padded_holding, jumpy_holding);
  const auto padded_report = levelWindowReport(padded_objective);
  const auto padded_line =
      std::find_if(padded_report.begin(), padded_report.end(),
                   [](const std::string& line) { return line.rfind("level 2 ", 0) == 0; });
  ASSERT_NE(padded_line, padded_report.end());
  EXPECT_NE(padded_line->find("its last 3 states may lie past a trajectory's end"),
            std::string::npos)
      << *padded_line;
}

TEST_F(TrainerTest, RecipeFieldsForTrajectoriesAndLevelBatchesAreCheckedByName) {
  fs::create_directories(dir_);
  auto write = [&](const std::string& extra_top, const std::string& extra_network) {
    std::string path = (dir_ / "recipe.yaml").string();
    std::ofstream(path) << "kind: diffusion\nout: " << (dir_ / "out").string()
                        << "\ndatasets: [data.bag]\n"
                        << extra_top << "network:\n"
                        << extra_network
                        << "  unet: {base_dim: 16, dim_mults: [1, 2], num_levels: 2}\n"
                           "  levels:\n"
                           "    - {level: 1, window: {horizon: 8, stride: 1, include_actions: "
                           "false}, conditions: [[0, 7]]}\n"
                           "    - {level: 2, window: {horizon: 8, stride: 2, include_actions: "
                           "false}, conditions: [[0, 7]]}\n"
                           "trainer: {steps: 1}\n";
    return path;
  };
  EXPECT_FALSE(loadTrainingRecipe(write("", "")).join_trajectories);
  EXPECT_TRUE(loadTrainingRecipe(write("trajectories: joined\n", "")).join_trajectories);
  try {
    loadTrainingRecipe(write("trajectories: glued\n", ""));
    ADD_FAILURE() << "accepted trajectories: glued";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'trajectories' is 'glued', expected as_recorded"),
              std::string::npos)
        << e.what();
  }
  const TrajectoryDataset dataset(records_, Normalizer::Kind::kLimits);
  const std::string mixed = write("", "  level_batches: mixed\n");
  EXPECT_NO_THROW(makeObjective(loadTrainingRecipe(mixed), dataset, mixed));
  const std::string bad = write("", "  level_batches: alternate\n");
  try {
    makeObjective(loadTrainingRecipe(bad), dataset, bad);
    ADD_FAILURE() << "accepted level_batches: alternate";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'network.level_batches' is 'alternate'"),
              std::string::npos)
        << e.what();
  }
}

// A level's `datasets` replace the recipe's for that level alone (the dense level on recorded
// segments, the jumpy ones on stitched rounds), normalised with the recipe's normaliser.
TEST_F(TrainerTest, ALevelDrawsFromItsOwnDatasetsAndABadOneIsNamed) {
  fs::create_directories(dir_);
  const std::string own_bag = (dir_ / "own.bag").string();
  hmd_sim::writeDatasetBag(own_bag, {records_.front()});
  const std::string other_scene_bag = (dir_ / "medium.bag").string();
  hmd_sim::writeDatasetBag(
      other_scene_bag,
      hmd_sim::makeSceneAdapter("maze2d-medium")->collectDemonstrations(400, 0, 1));
  auto write = [&](const std::string& level_one_datasets) {
    std::string path = (dir_ / "recipe.yaml").string();
    std::ofstream(path) << "kind: diffusion\nout: " << (dir_ / "out").string()
                        << "\ndatasets: [data.bag]\nnetwork:\n"
                           "  unet: {base_dim: 16, dim_mults: [1, 2], num_levels: 2}\n"
                           "  levels:\n"
                           "    - {level: 1, window: {horizon: 8, stride: 1, include_actions: "
                           "false}, conditions: [[0, 7]]"
                        << level_one_datasets
                        << "}\n"
                           "    - {level: 2, window: {horizon: 8, stride: 2, include_actions: "
                           "false}, conditions: [[0, 7]]}\n"
                           "trainer: {steps: 1}\n";
    return path;
  };
  const TrajectoryDataset dataset(records_, Normalizer::Kind::kLimits);
  int64_t recipe_windows = 0;
  for (int64_t i = 0; i < dataset.trajectories(); ++i) {
    recipe_windows += std::max(0, dataset.length(i) - 7);
  }
  const std::string own = write(", datasets: [" + own_bag + "]");
  auto objective = makeObjective(loadTrainingRecipe(own), dataset, own);
  auto* diffusion = dynamic_cast<DiffusionObjective*>(objective.get());
  ASSERT_NE(diffusion, nullptr);
  EXPECT_EQ(diffusion->validWindows(0), records_.front().length() - 7);
  EXPECT_EQ(diffusion->validWindows(1), [&] {
    int64_t windows = 0;
    for (int64_t i = 0; i < dataset.trajectories(); ++i) {
      windows += std::max(0, dataset.length(i) - 14);
    }
    return windows;
  }());
  EXPECT_LT(diffusion->validWindows(0), recipe_windows);
  auto generator = makeGenerator(5);
  EXPECT_TRUE(std::isfinite(objective->loss(4, generator).item<double>()));
  YAML::Emitter described;
  objective->describe(described);
  const YAML::Node levels = YAML::Load(described.c_str())["levels"];
  EXPECT_EQ(levels[0]["datasets"].as<std::vector<std::string>>(),
            std::vector<std::string>{own_bag});
  EXPECT_FALSE(levels[1]["datasets"]);

  const std::vector<std::pair<std::string, std::string>> refused{
      {", datasets: []", "network.levels[0]: field 'datasets' is empty"},
      {", datasets: [" + (dir_ / "missing.bag").string() + "]",
       "network.levels[0]: field 'datasets': "},
      {", datasets: [" + other_scene_bag + "]", "expected the recipe's maze2d-umaze"}};
  for (const auto& [field, message] : refused) {
    const std::string path = write(field);
    try {
      makeObjective(loadTrainingRecipe(path), dataset, path);
      ADD_FAILURE() << "accepted" << field;
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

// Mixed precision must train as well as float32: same seed, same batches, the last 40 steps'
// mean loss within 15% of each other and both well below where they started.
TEST_F(TrainerTest, Bf16TrainsATinyModelIntoTheSameLossBandAsFp32) {
  const TrajectoryDataset dataset(records_, Normalizer::Kind::kLimits);
  auto mean_loss = [](const std::vector<TrainLogRow>& log, size_t from, size_t to) {
    double sum = 0.0;
    for (size_t i = from; i < to; ++i) sum += log[i].loss;
    return sum / static_cast<double>(to - from);
  };
  std::vector<double> first;
  std::vector<double> last;
  for (const Precision precision : {Precision::kFloat32, Precision::kBFloat16}) {
    TrainerConfig c = config(200);
    c.batch = 16;
    c.checkpoint_every = 200;
    c.precision = precision;
    auto trained = objective(dataset);
    Trainer trainer(*trained, dataset.normalizer(), c, provenance(),
                    (dir_ / precisionName(precision)).string());
    trainer.run(false);
    ASSERT_EQ(trainer.log().size(), 200u);
    first.push_back(mean_loss(trainer.log(), 0, 20));
    last.push_back(mean_loss(trainer.log(), 160, 200));
  }
  EXPECT_LT(last[0], 0.5 * first[0]);
  EXPECT_LT(last[1], 0.5 * first[1]);
  EXPECT_NEAR(last[1], last[0], 0.15 * last[0]) << "fp32 " << last[0] << ", bf16 " << last[1];
}

TEST_F(TrainerTest, PrecisionFieldIsCheckedByNameAndWrittenBack) {
  EXPECT_EQ(parseTrainerConfig(YAML::Load("{precision: bf16}"), "r.yaml: trainer").precision,
            Precision::kBFloat16);
  EXPECT_EQ(parseTrainerConfig(YAML::Load("{steps: 3}"), "r.yaml: trainer").precision,
            Precision::kFloat32);
  try {
    parseTrainerConfig(YAML::Load("{precision: fp16}"), "r.yaml: trainer");
    ADD_FAILURE() << "accepted precision: fp16";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "r.yaml: trainer: field 'precision' is 'fp16', expected fp32 or bf16"),
              std::string::npos)
        << e.what();
  }
  TrainerConfig c;
  c.precision = Precision::kBFloat16;
  YAML::Emitter out;
  emitConfig(out, c);
  EXPECT_EQ(parseTrainerConfig(YAML::Load(out.c_str()), "emitted").precision, Precision::kBFloat16);
}
