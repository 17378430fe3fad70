#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hmd_planner/planning/model_files.h"
#include "hmd_planner/planning/trained_models.h"
#include "hmd_planner/training/trainer.h"
#include "hmd_sim/scene_registry.h"

namespace fs = std::filesystem;
using namespace hmd_planner;

namespace {

// A trained (two steps) tiny diffusion model directory, copied per test so each can damage it.
class ModelFilesTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    source_ = fs::temp_directory_path() / ("hmd_model_src_" + std::to_string(::getpid()));
    const TrajectoryDataset dataset(
        hmd_sim::makeSceneAdapter("maze2d-umaze")->collectDemonstrations(2000, 0, 2),
        Normalizer::Kind::kLimits);
    DiffusionObjective objective(dataset, UNetConfig{6, 16, {1, 2}, 5, 0},
                                 DiffusionConfig{10, false, true, 2, 1.0},
                                 {{0, WindowSpec{8, 1, true}}}, ConditionMode::kStartGoal, 0);
    TrainerConfig config;
    config.steps = 2;
    config.batch = 4;
    Trainer(objective, dataset.normalizer(), config, {"maze2d-umaze", 4, 2, {"memory"}, "test"},
            source_.string())
        .run(false);
  }
  static void TearDownTestSuite() { fs::remove_all(source_); }

  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hmd_model_copy_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::copy(source_, dir_, fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void editConfig(const std::string& from, const std::string& to) const {
    const fs::path file = dir_ / "config.yaml";
    std::ifstream in(file);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(file) << text;
  }

  std::string loadError() const {
    try {
      loadDiffusionModel(dir_.string());
    } catch (const ModelError& e) {
      return e.what();
    }
    return "";
  }

  static fs::path source_;
  fs::path dir_;
};
fs::path ModelFilesTest::source_;

}  // namespace

TEST_F(ModelFilesTest, LoadsIntact) { EXPECT_EQ(loadError(), ""); }

TEST_F(ModelFilesTest, MissingConfigNamesTheFile) {
  fs::remove(dir_ / "config.yaml");
  EXPECT_NE(loadError().find("config.yaml: file is missing"), std::string::npos) << loadError();
}

TEST_F(ModelFilesTest, TruncatedWeightsNameTheFile) {
  fs::resize_file(dir_ / "weights.pt", fs::file_size(dir_ / "weights.pt") / 3);
  EXPECT_NE(loadError().find("weights.pt"), std::string::npos) << loadError();
}

TEST_F(ModelFilesTest, CorruptYamlNamesTheFile) {
  std::ofstream(dir_ / "config.yaml") << "format: [unclosed";
  EXPECT_NE(loadError().find("config.yaml: not valid YAML"), std::string::npos) << loadError();
}

TEST_F(ModelFilesTest, MismatchedArchitectureNamesTheTensor) {
  editConfig("base_dim: 16", "base_dim: 24");
  const std::string error = loadError();
  EXPECT_NE(error.find("weights.pt: tensor"), std::string::npos) << error;
  EXPECT_NE(error.find("has shape"), std::string::npos) << error;
}

TEST_F(ModelFilesTest, WrongFieldsAreNamed) {
  editConfig("format: hmd_model/1", "format: hmd_model/9");
  EXPECT_NE(loadError().find("field 'format'"), std::string::npos) << loadError();
  SetUp();
  editConfig("n_steps: 10", "n_steps: -3");
  EXPECT_NE(loadError().find("n_steps"), std::string::npos) << loadError();
  SetUp();
  editConfig("horizon: 8", "horizon: seven");
  EXPECT_NE(loadError().find("horizon"), std::string::npos) << loadError();
  SetUp();
  editConfig("transition_dim: 6", "transition_dim: 5");
  EXPECT_NE(loadError().find("transition_dim"), std::string::npos) << loadError();
  SetUp();
  editConfig("kind: diffusion", "kind: reward");
  EXPECT_NE(loadError().find("field 'kind'"), std::string::npos) << loadError();
}

TEST_F(ModelFilesTest, SaveThenLoadGivesIdenticalOutputs) {
  const DiffusionModel model = loadDiffusionModel(dir_.string());
  saveWeights(*model.diffusion->model(), (dir_ / "copy.pt").string());
  TemporalUNet other(model.diffusion->model()->config());
  loadWeights(*other, (dir_ / "copy.pt").string());
  const auto x = torch::randn({2, 8, 6});
  const auto t = torch::tensor({1, 7});
  torch::NoGradGuard no_grad;
  EXPECT_TRUE(torch::equal(model.diffusion->model()->forward(x, t), other->forward(x, t)));
}
