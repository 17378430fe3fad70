// SAC: a real learning check on a small continuous task, exact resume, and the replay buffer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "hmd_planner/rl/sac_trainer.h"

namespace fs = std::filesystem;

namespace {

//! Drive a point on a line to the origin: x' = clip(x + 0.1 a, -1, 1), reward -|x'|, 20 steps
//! from x ~ U(-1, 1). A random policy scores about -10; going straight to 0 about -2.
class PointToOrigin : public hmd_sim::Env {
 public:
  const std::string& name() const override { return name_; }
  int obsDim() const override { return 1; }
  int actionDim() const override { return 1; }
  int stateDim() const override { return 1; }
  double dt() const override { return 0.1; }
  int episodeSteps() const override { return 20; }
  hmd_sim::Bounds observationBounds() const override {
    return {Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 1.0)};
  }
  hmd_sim::Bounds actionBounds() const override {
    return {Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 1.0)};
  }
  hmd_sim::ReferenceScores referenceScores() const override { return {-10.0, 0.0}; }
  Eigen::VectorXd observation() const override { return Eigen::VectorXd::Constant(1, x_); }
  Eigen::VectorXd state() const override { return observation(); }

 protected:
  void resetScene(const hmd_sim::ResetRequest& request) override {
    std::mt19937_64 rng(request.seed);
    x_ = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
  }
  double advance(const Eigen::VectorXd& action) override {
    x_ = std::clamp(x_ + 0.1 * std::clamp(action[0], -1.0, 1.0), -1.0, 1.0);
    return -std::abs(x_);
  }
  void writeState(const Eigen::VectorXd& state) override { x_ = state[0]; }

 private:
  std::string name_ = "point-to-origin";
  double x_ = 0.0;
};

hmd_planner::SacTrainerConfig smallRecipe() {
  hmd_planner::SacTrainerConfig config;
  config.total_steps = 3000;
  config.random_steps = 400;
  config.batch = 64;
  config.buffer_capacity = 5000;
  config.eval_every = 1000;
  config.eval_episodes = 10;
  config.checkpoint_every = 100000;
  config.seed = 3;
  config.hyper.hidden = 32;
  config.hyper.learning_rate = 1e-3;
  config.hyper.discount = 0.9;
  return config;
}

hmd_planner::EnvFactory pointFactory() {
  return [] { return std::make_unique<PointToOrigin>(); };
}

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

//! eval.csv without its last column (the measured rate, which differs from run to run).
std::string evalRowsWithoutRate(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::string out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

class SacTest : public ::testing::Test {
 protected:
  void SetUp() override {
    torch::set_num_threads(1);
    dir_ = fs::temp_directory_path() / ("hmd_sac_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

}  // namespace

TEST_F(SacTest, LearnsToDriveThePointToTheOrigin) {
  hmd_planner::SacTrainer trainer(pointFactory(), smallRecipe(), (dir_ / "run").string());
  const double before = trainer.evaluate(20);
  trainer.run(3000);
  const double after = trainer.evaluate(20);
  // A random or untrained policy sits around -10; the best possible is about -2.
  EXPECT_LT(before, -5.0);
  EXPECT_GT(after, -3.5) << "before training " << before;
  EXPECT_TRUE(fs::exists(dir_ / "run" / "actor.pt"));
  EXPECT_TRUE(fs::exists(dir_ / "run" / "actors" / "actor-3000.pt"));
  EXPECT_TRUE(fs::exists(dir_ / "run" / "checkpoint" / "agent.pt"));
  const std::string eval = readText(dir_ / "run" / "eval.csv");
  EXPECT_EQ(std::count(eval.begin(), eval.end(), '\n'), 4) << eval;  // header + 3 evaluations
}

TEST_F(SacTest, ResumeAfterAStopGivesTheSameLossesAsOneRun) {
  hmd_planner::SacTrainerConfig config = smallRecipe();
  config.total_steps = 1600;
  {
    hmd_planner::SacTrainer once(pointFactory(), config, (dir_ / "once").string());
    once.run(1600);
  }
  {
    hmd_planner::SacTrainer first(pointFactory(), config, (dir_ / "staged").string());
    EXPECT_EQ(first.run(800), 800);
  }
  // A new process would build a fresh trainer on the directory: it resumes at step 800.
  hmd_planner::SacTrainer second(pointFactory(), config, (dir_ / "staged").string());
  EXPECT_EQ(second.step(), 800);
  second.run(1600);
  const std::string once_losses = readText(dir_ / "once" / "train.csv");
  EXPECT_FALSE(once_losses.empty());
  EXPECT_EQ(readText(dir_ / "staged" / "train.csv"), once_losses);
  EXPECT_EQ(evalRowsWithoutRate(dir_ / "staged" / "eval.csv"),
            evalRowsWithoutRate(dir_ / "once" / "eval.csv"));
}

TEST_F(SacTest, AResumeWithAnotherRecipeIsRefusedNamingTheFile) {
  hmd_planner::SacTrainerConfig config = smallRecipe();
  config.total_steps = 100;
  { hmd_planner::SacTrainer(pointFactory(), config, (dir_ / "r").string()).run(100); }
  config.batch = 32;
  try {
    hmd_planner::SacTrainer(pointFactory(), config, (dir_ / "r").string());
    FAIL() << "another recipe was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("run.yaml"), std::string::npos) << e.what();
  }
}

TEST(ReplayBuffer, KeepsTheNewestTransitionsAndOnlyTerminationsStopBootstraps) {
  hmd_planner::ReplayBuffer buffer(3, 1, 1, 2);
  for (int i = 0; i < 5; ++i) {
    const float obs = static_cast<float>(i);
    const float action = -obs;
    const float next = obs + 1;
    const float state[2] = {obs, 2 * obs};
    buffer.add(&obs, &action, 10.0F * obs, &next, state, i == 3, i == 4);
  }
  EXPECT_EQ(buffer.size(), 3);
  EXPECT_EQ(buffer.added(), 5);
  EXPECT_EQ(*buffer.observationAt(0), 2.0F);  // oldest held
  EXPECT_EQ(*buffer.observationAt(2), 4.0F);
  EXPECT_EQ(buffer.stateAt(1)[1], 6.0F);
  EXPECT_TRUE(buffer.terminatedAt(1));
  EXPECT_TRUE(buffer.truncatedAt(2));
  std::mt19937_64 rng(0);
  const auto batch = buffer.sample(200, rng);
  for (int k = 0; k < batch.size; ++k) {
    const bool terminal = batch.observations[static_cast<size_t>(k)] == 3.0F;
    EXPECT_EQ(batch.terminals[static_cast<size_t>(k)], terminal ? 1.0F : 0.0F);
    EXPECT_EQ(batch.rewards[static_cast<size_t>(k)],
              10.0F * batch.observations[static_cast<size_t>(k)]);
  }
  const fs::path file = fs::temp_directory_path() / "hmd_buffer_test.bin";
  buffer.save(file.string());
  hmd_planner::ReplayBuffer copy(3, 1, 1, 2);
  copy.load(file.string());
  EXPECT_EQ(*copy.observationAt(0), 2.0F);
  EXPECT_TRUE(copy.truncatedAt(2));
  hmd_planner::ReplayBuffer other(4, 1, 1, 2);
  EXPECT_THROW(other.load(file.string()), std::runtime_error);
  fs::resize_file(file, 100);
  EXPECT_THROW(copy.load(file.string()), std::runtime_error);
  fs::remove(file);
}
