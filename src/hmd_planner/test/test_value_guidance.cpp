#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "hmd_planner/control/action_controllers.h"
#include "hmd_planner/control/closed_loop.h"
#include "hmd_planner/guidance/value_guide.h"
#include "hmd_planner/planning/model_files.h"
#include "hmd_planner/planning/recursive_planner.h"
#include "hmd_planner/rl/policy_collector.h"
#include "hmd_planner/training/trainer.h"
#include "hmd_planner/training/training_recipe.h"
#include "hmd_planner/training/value_objective.h"
#include "hmd_sim/scene_registry.h"

namespace fs = std::filesystem;
using namespace hmd_planner;

namespace {

// A toy return landscape: a point that moves at its own constant speed along x for 24 steps,
// rewarded its speed each step (velocity in the observation, action = speed), so a window's
// return-to-go grows with the speed it shows.
std::vector<hmd_sim::TrajectoryRecord> toyRecords(int count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> speed_of(0.0F, 1.0F);
  std::vector<hmd_sim::TrajectoryRecord> records;
  for (int i = 0; i < count; ++i) {
    hmd_sim::TrajectoryRecord r;
    r.scene = "toy";
    r.id = static_cast<uint64_t>(i);
    r.obs_dim = 2;
    r.action_dim = 1;
    const float speed = speed_of(rng);
    for (int t = 0; t < 24; ++t) {
      r.observations.insert(r.observations.end(), {0.1F * speed * static_cast<float>(t), speed});
      r.actions.push_back(speed);
      r.rewards.push_back(speed);
    }
    records.push_back(std::move(r));
  }
  return records;
}

// A random walk x_t+1 = x_t + 0.1 a_t with uniform actions, rewarded the action: the data hold
// every action sequence, so unguided sampling averages a return near 0 and guidance has room.
std::vector<hmd_sim::TrajectoryRecord> randomWalkRecords(int count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> uniform(-1.0F, 1.0F);
  std::vector<hmd_sim::TrajectoryRecord> records;
  for (int i = 0; i < count; ++i) {
    hmd_sim::TrajectoryRecord r;
    r.scene = "toy";
    r.id = static_cast<uint64_t>(i);
    r.obs_dim = 1;
    r.action_dim = 1;
    float x = uniform(rng);
    for (int t = 0; t < 24; ++t) {
      const float a = uniform(rng);
      r.observations.push_back(x);
      r.actions.push_back(a);
      r.rewards.push_back(a);
      x += 0.1F * a;
    }
    records.push_back(std::move(r));
  }
  return records;
}

ValueConfig toyValueConfig(int transition_dim = 3) {
  ValueConfig c;
  c.transition_dim = transition_dim;
  c.horizon = 8;
  c.base_dim = 16;
  c.dim_mults = {1, 2};
  return c;
}

TrainerConfig toyTrainer(int64_t steps) {
  TrainerConfig c;
  c.steps = steps;
  c.batch = 64;
  c.learning_rate = 2e-3;
  c.ema_start = 10;
  c.ema_every = 1;
  c.ema_decay = 0.9;
  c.log_every = 50;
  c.checkpoint_every = steps;
  c.threads = 1;
  return c;
}

class ValueGuidanceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hmd_value_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Trains the toy value head (20 diffusion steps) and loads it back.
  ValueModel trainValue(const TrajectoryDataset& dataset, int64_t steps) const {
    ValueObjective objective(dataset, toyValueConfig(dataset.actionDim() + dataset.obsDim()), 20,
                             ValueTargetConfig{0.9, -100.0}, 3);
    Trainer trainer(objective, dataset.normalizer(), toyTrainer(steps),
                    {"toy", dataset.obsDim(), dataset.actionDim(), {}, "test"},
                    (dir_ / "value").string());
    trainer.run(false);
    return loadValueModel((dir_ / "value").string());
  }

  // A tiny HM-Diffuser on hopper windows (levels j = (1, 4), 8 states; with_actions: actions
  // beside the states at both levels, Diffuser's action weight), an inverse-dynamics head and the
  // top level's value head (`top`), trained briefly into dir_/{diffusion, inverse_dynamics, value}.
  void trainTinyHmd(const TrajectoryDataset& dataset, bool with_actions,
                    const ValueConfig& top) const {
    const Provenance provenance{"hopper", dataset.obsDim(), dataset.actionDim(), {}, "test", {}};
    const int da = with_actions ? dataset.actionDim() : 0;
    DiffusionObjective diffusion_objective(
        dataset, UNetConfig{da + dataset.obsDim(), 16, {1, 2}, 5, 2},
        DiffusionConfig{20, false, false, da, with_actions ? 10.0 : 1.0},
        {{1, WindowSpec{8, 1, with_actions}, {{0, 4}}}, {2, WindowSpec{8, 4, with_actions}, {{0}}}},
        ConditionMode::kStart, 4);
    Trainer(diffusion_objective, dataset.normalizer(), toyTrainer(30), provenance,
            (dir_ / "diffusion").string())
        .run(false);
    HeadObjective idm(dataset, HeadObjective::Head::kInverseDynamics, {32}, 1);
    Trainer(idm, dataset.normalizer(), toyTrainer(20), provenance,
            (dir_ / "inverse_dynamics").string())
        .run(false);
    ValueObjective value_objective(dataset, top, 20, ValueTargetConfig{}, 3);
    Trainer(value_objective, dataset.normalizer(), toyTrainer(30), provenance,
            (dir_ / "value").string())
        .run(false);
  }

  fs::path dir_;
};

// Spearman's rank correlation.
double rankCorrelation(const std::vector<double>& a, const std::vector<double>& b) {
  auto ranks = [](const std::vector<double>& v) {
    std::vector<size_t> order(v.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](size_t i, size_t j) { return v[i] < v[j]; });
    std::vector<double> rank(v.size());
    for (size_t k = 0; k < order.size(); ++k) rank[order[k]] = static_cast<double>(k);
    return rank;
  };
  const auto ra = ranks(a);
  const auto rb = ranks(b);
  const double n = static_cast<double>(a.size());
  double d2 = 0.0;
  for (size_t i = 0; i < ra.size(); ++i) d2 += (ra[i] - rb[i]) * (ra[i] - rb[i]);
  return 1.0 - 6.0 * d2 / (n * (n * n - 1.0));
}

// 3000 steps of the committed hopper expert (sampled actions) for the hierarchical planners.
std::vector<hmd_sim::TrajectoryRecord> expertHopper(uint64_t seed) {
  PolicyCollectConfig collect;
  collect.scene = "hopper";
  collect.actor_file = std::string(HMD_SOURCE_DIR) + "/models/policies/hopper-expert/actor.pt";
  collect.transitions = 3000;
  collect.seed = seed;
  collect.threads = 1;
  return collectPolicyEpisodes(collect);
}

// The value head of a jumpy top level: 8 hopper observations 4 steps apart, no actions.
ValueConfig jumpyHopperValue() {
  ValueConfig c;
  c.transition_dim = 11;
  c.horizon = 8;
  c.base_dim = 16;
  c.dim_mults = {1, 2};
  c.stride = 4;
  c.include_actions = false;
  return c;
}

}  // namespace

TEST(DiscountedReturns, SumToTheTrajectorysEndWithThePenaltyOnATerminalLastStep) {
  auto records = toyRecords(2, 0);
  for (auto& r : records) {
    r.observations.resize(6);
    r.actions.resize(3);
    r.rewards = {1.0F, 2.0F, 4.0F};
  }
  records[1].terminated = true;
  const TrajectoryDataset dataset(records, Normalizer::Kind::kLimits);
  const auto returns = discountedReturns(dataset, ValueTargetConfig{0.5, -100.0});
  ASSERT_EQ(returns.size(), 2U);
  EXPECT_FLOAT_EQ(returns[0][2], 4.0F);
  EXPECT_FLOAT_EQ(returns[0][1], 2.0F + 0.5F * 4.0F);
  EXPECT_FLOAT_EQ(returns[0][0], 1.0F + 0.5F * 4.0F);
  EXPECT_FLOAT_EQ(returns[1][2], 4.0F - 100.0F);
  EXPECT_FLOAT_EQ(returns[1][0], 1.0F + 0.5F * (2.0F + 0.5F * (4.0F - 100.0F)));
}

TEST(DiscountedReturns, AFixedHorizonSumsItsStepsAndLeavesShortStartsWithoutATarget) {
  auto records = toyRecords(2, 0);
  for (auto& r : records) {
    r.observations.resize(8);
    r.actions.resize(4);
    r.rewards = {1.0F, 2.0F, 4.0F, 8.0F};
  }
  records[1].terminated = true;
  const TrajectoryDataset dataset(records, Normalizer::Kind::kLimits);
  ValueTargetConfig targets{0.5, -100.0};
  targets.return_horizon = 2;
  const auto returns = discountedReturns(dataset, targets);
  EXPECT_FLOAT_EQ(returns[0][0], 1.0F + 0.5F * 2.0F);
  EXPECT_FLOAT_EQ(returns[0][2], 4.0F + 0.5F * 8.0F);
  EXPECT_TRUE(std::isnan(returns[0][3]));  // one step left of two, and no fall to count
  // A trajectory that falls has its target to the fall, penalty included.
  EXPECT_FLOAT_EQ(returns[1][3], 8.0F - 100.0F);
  EXPECT_FLOAT_EQ(returns[1][2], 4.0F + 0.5F * (8.0F - 100.0F));
}

// Kitchen's reward counts the subtasks done so far: its increase is +1 where one completes, and
// the return of increases counts the completions ahead, not the steps left.
TEST(DiscountedReturns, RewardIncreasesSumTheCompletionsAheadAndNotTheStepsLeft) {
  auto records = toyRecords(2, 0);
  for (auto& r : records) {
    r.observations.resize(10);
    r.actions.resize(5);
  }
  records[0].rewards = {1.0F, 1.0F, 2.0F, 2.0F, 2.0F};
  records[1].rewards = {2.0F, 2.0F, 2.0F, 2.0F, 3.0F};
  const TrajectoryDataset dataset(records, Normalizer::Kind::kLimits);
  ValueTargetConfig targets{0.5, 0.0};
  targets.reward = RewardTarget::kIncrease;
  const auto returns = discountedReturns(dataset, targets);
  EXPECT_FLOAT_EQ(returns[0][0], 0.25F);  // the completion at step 2, two steps ahead
  EXPECT_FLOAT_EQ(returns[0][1], 0.5F);
  EXPECT_FLOAT_EQ(returns[0][2], 1.0F);
  EXPECT_FLOAT_EQ(returns[0][3], 0.0F);     // nothing completes after: the steps left add nothing
  EXPECT_FLOAT_EQ(returns[1][0], 0.0625F);  // a first step has no increase (0), then 0.5^4
  EXPECT_FLOAT_EQ(returns[1][4], 1.0F);
  targets.return_horizon = 2;
  EXPECT_FLOAT_EQ(discountedReturns(dataset, targets)[0][1], 0.5F);
  EXPECT_EQ(parseRewardTarget("recorded"), RewardTarget::kRecorded);
  EXPECT_EQ(rewardTargetName(parseRewardTarget("increase")), "increase");
  EXPECT_THROW(parseRewardTarget("delta"), std::invalid_argument);
}

TEST(ValueObjective, RefusesAReturnHorizonNoWindowHas) {
  const TrajectoryDataset dataset(toyRecords(4, 0), Normalizer::Kind::kLimits);
  ValueTargetConfig targets;
  targets.return_horizon = 10000;
  try {
    const ValueObjective objective(dataset, toyValueConfig(dataset.actionDim() + dataset.obsDim()),
                                   20, targets, 3);
    FAIL() << "a return horizon longer than every trajectory was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("return_horizon"), std::string::npos) << e.what();
  }
}

TEST_F(ValueGuidanceTest, ValueHeadRanksWindowsByTheirReturn) {
  const TrajectoryDataset dataset(toyRecords(200, 1), Normalizer::Kind::kLimits);
  const ValueModel value = trainValue(dataset, 400);
  // Clean windows (t = 0) from trajectories the training never saw.
  const TrajectoryDataset held_out(toyRecords(64, 99), dataset.normalizer());
  WindowSampler windows(held_out, WindowSpec{8, 1, true}, 5);
  std::vector<std::pair<int64_t, int>> origins;
  const torch::Tensor x = windows.sample(64, &origins);
  const auto truth = discountedReturns(held_out, ValueTargetConfig{0.9, -100.0});
  torch::NoGradGuard no_grad;
  const torch::Tensor predicted = value(x, torch::zeros({64}, torch::kLong));
  std::vector<double> want;
  std::vector<double> got;
  for (int64_t b = 0; b < 64; ++b) {
    const auto& [trajectory, start] = origins[static_cast<size_t>(b)];
    want.push_back(truth[static_cast<size_t>(trajectory)][static_cast<size_t>(start)]);
    got.push_back(predicted[b].item<double>());
  }
  EXPECT_GT(rankCorrelation(want, got), 0.8);
}

// HD's and HM-Diffuser's top levels plan observations `stride` steps apart: the value head of
// such windows (stride 2, no actions) must rank them by the return-to-go from their first step.
TEST_F(ValueGuidanceTest, ValueHeadOnJumpyStateWindowsRanksThemByTheirReturn) {
  const TrajectoryDataset dataset(toyRecords(200, 1), Normalizer::Kind::kLimits);
  ValueConfig config = toyValueConfig(dataset.obsDim());
  config.stride = 2;
  config.include_actions = false;
  ValueObjective objective(dataset, config, 20, ValueTargetConfig{0.9, -100.0}, 3);
  Trainer(objective, dataset.normalizer(), toyTrainer(400),
          {"toy", dataset.obsDim(), dataset.actionDim(), {}, "test", {}}, (dir_ / "value").string())
      .run(false);
  const ValueModel value = loadValueModel((dir_ / "value").string());
  EXPECT_EQ(value.value->config().stride, 2);
  EXPECT_FALSE(value.value->config().include_actions);
  const TrajectoryDataset held_out(toyRecords(64, 99), dataset.normalizer());
  WindowSampler windows(held_out, WindowSpec{8, 2, false}, 5);
  std::vector<std::pair<int64_t, int>> origins;
  const torch::Tensor x = windows.sample(64, &origins);
  ASSERT_EQ(x.size(2), 2);
  const auto truth = discountedReturns(held_out, ValueTargetConfig{0.9, -100.0});
  torch::NoGradGuard no_grad;
  const torch::Tensor predicted = value(x, torch::zeros({64}, torch::kLong));
  std::vector<double> want;
  std::vector<double> got;
  for (int64_t b = 0; b < 64; ++b) {
    const auto& [trajectory, start] = origins[static_cast<size_t>(b)];
    want.push_back(truth[static_cast<size_t>(trajectory)][static_cast<size_t>(start)]);
    got.push_back(predicted[b].item<double>());
  }
  EXPECT_GT(rankCorrelation(want, got), 0.8);
  // Channels that count the actions are refused when the windows hold none.
  ValueConfig counting_actions = config;
  counting_actions.transition_dim = dataset.actionDim() + dataset.obsDim();
  EXPECT_THROW(ValueObjective(dataset, counting_actions, 20, ValueTargetConfig{}, 3),
               std::invalid_argument);
}

TEST_F(ValueGuidanceTest, GuidanceRaisesTheValueOfSampledWindows) {
  const TrajectoryDataset dataset(randomWalkRecords(300, 1), Normalizer::Kind::kLimits);
  const ValueModel value = trainValue(dataset, 400);
  DiffusionObjective diffusion_objective(dataset, UNetConfig{2, 16, {1, 2}, 5, 0},
                                         DiffusionConfig{20, false, true, 1, 1.0},
                                         {{0, WindowSpec{8, 1, true}}}, ConditionMode::kStart, 4);
  Trainer trainer(diffusion_objective, dataset.normalizer(), toyTrainer(400),
                  {"toy", 1, 1, {}, "test"}, (dir_ / "diffusion").string());
  trainer.run(false);
  const DiffusionModel model = loadDiffusionModel((dir_ / "diffusion").string());
  Inpainting condition(64, 8, 2);
  condition.set(0, 1, dataset.normalizer().normalize(torch::tensor({0.0F, 0.0F})).slice(0, 1, 2));
  GuideSettings settings;
  settings.scale = 1.0;
  settings.t_stopgrad = 1;
  // The planned actions' discounted sum, what the value stands for inside the window.
  auto mean_action = [&](const SampleGuide& guide) {
    auto generator = makeGenerator(7);
    const torch::Tensor x0 = model.diffusion->sampleDdpm(condition, {}, generator, guide);
    return dataset.normalizer().unnormalize(x0.reshape({-1, 2})).select(1, 0).mean().item<double>();
  };
  const double unguided = mean_action({});
  const double guided = mean_action(makeValueGuide(value, settings, condition));
  // Measured 0.011 unguided, 0.157 guided; one sample mean's standard error is about 0.026.
  EXPECT_GT(guided, unguided + 0.1) << "unguided " << unguided << ", guided " << guided;
}

TEST_F(ValueGuidanceTest, GuideRefusesAWindowOrScheduleTheValueWasNotTrainedOn) {
  const TrajectoryDataset dataset(toyRecords(50, 1), Normalizer::Kind::kLimits);
  const ValueModel value = trainValue(dataset, 2);
  Inpainting condition(2, 16, 3);
  const SampleGuide guide = makeValueGuide(value, GuideSettings{}, condition);
  try {
    guide(torch::zeros({2, 16, 3}), torch::full({2}, 5, torch::kLong), torch::ones({2, 1, 1}));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("windows of 8 x 3"), std::string::npos) << e.what();
  }
  const SampleGuide short_guide = makeValueGuide(value, GuideSettings{}, Inpainting(2, 8, 3));
  try {
    short_guide(torch::zeros({2, 8, 3}), torch::full({2}, 30, torch::kLong),
                torch::ones({2, 1, 1}));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("trained on 20 diffusion steps"), std::string::npos)
        << e.what();
  }
  GuideSettings bad;
  bad.n_guide_steps = -1;
  EXPECT_THROW(makeValueGuide(value, bad, condition), std::invalid_argument);
}

TEST_F(ValueGuidanceTest, ValueRecipeFieldsAreCheckedByName) {
  const TrajectoryDataset dataset(toyRecords(20, 1), Normalizer::Kind::kLimits);
  TrainingRecipe recipe;
  recipe.kind = "value";
  recipe.network = YAML::Load("{value: {horizon: 8, base_dim: 12}}");
  try {
    makeObjective(recipe, dataset, "recipe.yaml");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'base_dim'"), std::string::npos) << e.what();
  }
  recipe.network = YAML::Load("{value: {horizon: 40, base_dim: 16, dim_mults: [1, 2]}}");
  try {
    makeObjective(recipe, dataset, "recipe.yaml");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("no trajectory spans 40 steps"), std::string::npos)
        << e.what();
  }
  recipe.network =
      YAML::Load("{value: {horizon: 8, base_dim: 16, dim_mults: [1, 2]}, reward: increment}");
  try {
    makeObjective(recipe, dataset, "recipe.yaml");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'reward' is 'increment': expected recorded"),
              std::string::npos)
        << e.what();
  }
  recipe.network = YAML::Load("{value: {horizon: 8, base_dim: 16, dim_mults: [1, 2]}}");
  EXPECT_EQ(makeObjective(recipe, dataset, "recipe.yaml")->kind(), "value");
}

TEST_F(ValueGuidanceTest, AHeadRecordsTheRewardItSummedAndALoaderRefusesAnUnknownOne) {
  const TrajectoryDataset dataset(toyRecords(20, 1), Normalizer::Kind::kLimits);
  ValueTargetConfig targets{0.9, 0.0};
  targets.reward = RewardTarget::kIncrease;
  ValueObjective objective(dataset, toyValueConfig(dataset.actionDim() + dataset.obsDim()), 20,
                           targets, 3);
  Trainer trainer(objective, dataset.normalizer(), toyTrainer(10),
                  {"toy", dataset.obsDim(), dataset.actionDim(), {}, "test"},
                  (dir_ / "value").string());
  trainer.run(false);
  EXPECT_EQ(loadValueModel((dir_ / "value").string()).targets.reward, RewardTarget::kIncrease);
  const fs::path config = dir_ / "value" / "config.yaml";
  YAML::Node root = YAML::LoadFile(config.string());
  root["network"]["reward"] = "delta";
  std::ofstream(config) << root;
  try {
    loadValueModel((dir_ / "value").string());
    FAIL() << "a head whose reward is 'delta' was loaded";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'reward' is 'delta'"), std::string::npos)
        << e.what();
  }
}

// Diffuser's locomotion planning through the Planner interface: objective "return" samples the
// start-conditioned batch with guidance and keeps the most valuable candidate; a planner without
// a value head, or a head for other windows, is refused by name.
TEST_F(ValueGuidanceTest, ReturnObjectivePlansAHopperStartWithGuidanceAndRanksByValue) {
  PolicyCollectConfig collect;
  collect.scene = "hopper";
  collect.transitions = 2000;
  collect.seed = 4;
  collect.threads = 1;
  const auto records = collectPolicyEpisodes(collect);
  const TrajectoryDataset dataset(records, Normalizer::Kind::kLimits);
  const Provenance provenance{"hopper", dataset.obsDim(), dataset.actionDim(), {}, "test"};
  DiffusionObjective diffusion_objective(dataset, UNetConfig{14, 16, {1, 2}, 5, 0},
                                         DiffusionConfig{20, false, false, 3, 10.0},
                                         {{0, WindowSpec{8, 1, true}}}, ConditionMode::kStart, 4);
  Trainer(diffusion_objective, dataset.normalizer(), toyTrainer(30), provenance,
          (dir_ / "diffusion").string())
      .run(false);
  ValueConfig value_config;
  value_config.transition_dim = 14;
  value_config.horizon = 8;
  value_config.base_dim = 16;
  value_config.dim_mults = {1, 2};
  ValueObjective value_objective(dataset, value_config, 20, ValueTargetConfig{}, 3);
  Trainer(value_objective, dataset.normalizer(), toyTrainer(30), provenance,
          (dir_ / "value").string())
      .run(false);
  const auto scene = hmd_sim::makeSceneAdapter("hopper");
  const SamplerSettings ddpm{"ddpm", 20, 0.0};
  FlatPlanner planner(scene, loadDiffusionModel((dir_ / "diffusion").string()), ddpm, 8,
                      loadValueModel((dir_ / "value").string()), GuideSettings{});
  EXPECT_TRUE(planner.maximisesReturn());
  PlanRequest request;
  request.objective = "return";
  request.start =
      Eigen::Map<const Eigen::VectorXf>(records.front().observationAt(0), 11).cast<double>();
  const PlanResult plan = planner.plan(request);
  ASSERT_EQ(plan.candidate_value.size(), 8U);
  EXPECT_EQ(plan.dense.rows(), 8);
  EXPECT_EQ(plan.dense.cols(), 11);
  EXPECT_EQ(plan.actions.rows(), 7);
  EXPECT_EQ(plan.actions.cols(), 3);
  EXPECT_LT((plan.dense.row(0).transpose() - request.start).norm(), 1e-4);
  for (double v : plan.candidate_value) EXPECT_TRUE(std::isfinite(v));
  // The same request with another seed keeps its own batch's best.
  request.seed = 1;
  EXPECT_EQ(planner.plan(request).candidate_value.size(), 8U);

  FlatPlanner goal_only(scene, loadDiffusionModel((dir_ / "diffusion").string()), ddpm, 8);
  try {
    goal_only.plan(request);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("field 'value'"), std::string::npos) << e.what();
  }
  value_config.horizon = 12;
  ValueObjective long_value(dataset, value_config, 20, ValueTargetConfig{}, 3);
  Trainer(long_value, dataset.normalizer(), toyTrainer(2), provenance,
          (dir_ / "long_value").string())
      .run(false);
  try {
    FlatPlanner mismatched(scene, loadDiffusionModel((dir_ / "diffusion").string()), ddpm, 8,
                           loadValueModel((dir_ / "long_value").string()), GuideSettings{});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("windows of 12 x 14"), std::string::npos) << e.what();
  }
}

// HM-Diffuser's return planning, the seed's Gym-MuJoCo layout j = (1, 4): the top level (8 states
// 4 steps apart) is sampled from the start with value guidance, refined to the dense level by
// inpainting, and the candidate the value ranks highest is kept.
TEST_F(ValueGuidanceTest, HmdReturnObjectiveGuidesTheTopLevelAndRefinesItDensely) {
  const auto records = expertHopper(4);
  const TrajectoryDataset dataset(records, Normalizer::Kind::kGaussian);
  const Provenance provenance{"hopper", dataset.obsDim(), dataset.actionDim(), {}, "test", {}};
  const ValueConfig top = jumpyHopperValue();
  trainTinyHmd(dataset, false, top);

  const auto scene = hmd_sim::makeSceneAdapter("hopper");
  const LevelLayout layout{{1, 4}, 7, 8};
  auto planner = [&](const std::string& value_dir) {
    return RecursivePlanner(scene, loadDiffusionModel((dir_ / "diffusion").string()), std::nullopt,
                            loadHeadModel((dir_ / "inverse_dynamics").string(), "inverse_dynamics"),
                            layout, SamplerSettings{"ddpm", 20, 0.0}, 4,
                            loadValueModel((dir_ / value_dir).string()), GuideSettings{});
  };
  RecursivePlanner hmd = planner("value");
  EXPECT_TRUE(hmd.maximisesReturn());
  PlanRequest request;
  request.objective = "return";
  request.start =
      Eigen::Map<const Eigen::VectorXf>(records.front().observationAt(0), 11).cast<double>();
  const PlanResult plan = hmd.plan(request);
  ASSERT_EQ(plan.candidate_value.size(), 4U);
  for (double v : plan.candidate_value) EXPECT_TRUE(std::isfinite(v));
  ASSERT_EQ(plan.levels.size(), 2U);
  EXPECT_EQ(plan.levels[0].level, 2);
  EXPECT_EQ(plan.levels[0].states.rows(), 8);
  // Seven top intervals of four steps, refined: 29 dense states from the start, through every
  // top-level subgoal, with inverse-dynamics actions between them.
  ASSERT_EQ(plan.dense.rows(), 29);
  EXPECT_LT((plan.dense.row(0).transpose() - request.start).norm(), 1e-4);
  for (int k = 0; k < 8; ++k) {
    EXPECT_LT((plan.dense.row(Eigen::Index{4} * k) - plan.levels[0].states.row(k)).norm(), 1e-4)
        << k;
  }
  EXPECT_EQ(plan.actions.rows(), 28);
  EXPECT_EQ(plan.actions.cols(), 3);
  // No goal sized it: a closed loop must not follow it with the goal-seeking route keeper. The
  // loop replans every step from the observation and acts through inverse dynamics.
  EXPECT_FALSE(plan.sized);
  const auto env = scene->makeEnv();
  env->reset(hmd_sim::ResetRequest{0, std::nullopt, std::nullopt});
  ClosedLoop loop([&](const PlanRequest& r) { return hmd.plan(r); }, scene,
                  ReplanSchedule{1, 2, 26},
                  std::make_unique<InverseDynamicsController>(*hmd.inverseDynamics(), env->obsDim(),
                                                              env->actionBounds()));
  PlanRequest first = request;
  first.start = env->observation();
  loop.begin(first);
  for (int t = 0; t < 3; ++t) {
    const Eigen::VectorXd action = loop.act(env->observation());
    ASSERT_EQ(action.size(), 3);
    EXPECT_TRUE(action.allFinite());
    env->step(action);
  }
  EXPECT_EQ(loop.replans(), 2);

  // A dense value head (Diffuser's windows) cannot guide the top level; the message says why.
  ValueConfig dense = top;
  dense.stride = 1;
  ValueObjective dense_objective(dataset, dense, 20, ValueTargetConfig{}, 3);
  Trainer(dense_objective, dataset.normalizer(), toyTrainer(2), provenance,
          (dir_ / "dense_value").string())
      .run(false);
  try {
    planner("dense_value");
    FAIL() << "expected the dense value head to be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("stride 4, states only"), std::string::npos) << e.what();
  }
  // Without a value head the same planner serves goals only.
  RecursivePlanner goal_only(scene, loadDiffusionModel((dir_ / "diffusion").string()), std::nullopt,
                             std::nullopt, layout, SamplerSettings{"ddpm", 20, 0.0}, 4);
  EXPECT_FALSE(goal_only.maximisesReturn());
  EXPECT_THROW(goal_only.plan(request), std::invalid_argument);
}

// HM-Diffuser planning actions beside states (windows with actions at both levels, as Diffuser
// plans them): the top level is guided by a value of its windows with actions, refinement pins
// only the parent's states, and the plan's actions are the dense level's own, so a planner with
// an inverse-dynamics head returns the same actions as one without.
TEST_F(ValueGuidanceTest, HmdPlanningActionsActsThroughItsDenseLevelsOwnActions) {
  const auto records = expertHopper(5);
  const TrajectoryDataset dataset(records, Normalizer::Kind::kGaussian);
  const Provenance provenance{"hopper", dataset.obsDim(), dataset.actionDim(), {}, "test", {}};
  ValueConfig top = jumpyHopperValue();
  top.transition_dim = 14;
  top.include_actions = true;
  trainTinyHmd(dataset, true, top);
  ValueObjective states_objective(dataset, jumpyHopperValue(), 20, ValueTargetConfig{}, 3);
  Trainer(states_objective, dataset.normalizer(), toyTrainer(2), provenance,
          (dir_ / "states_value").string())
      .run(false);

  const auto scene = hmd_sim::makeSceneAdapter("hopper");
  const LevelLayout layout{{1, 4}, 7, 8};
  auto planner = [&](const std::string& value_dir, bool with_idm) {
    std::optional<HeadModel> head;
    if (with_idm) head = loadHeadModel((dir_ / "inverse_dynamics").string(), "inverse_dynamics");
    return RecursivePlanner(scene, loadDiffusionModel((dir_ / "diffusion").string()), std::nullopt,
                            std::move(head), layout, SamplerSettings{"ddpm", 20, 0.0}, 4,
                            loadValueModel((dir_ / value_dir).string()), GuideSettings{});
  };
  RecursivePlanner hmd = planner("value", false);
  PlanRequest request;
  request.objective = "return";
  request.seed = 3;
  request.start =
      Eigen::Map<const Eigen::VectorXf>(records.front().observationAt(0), 11).cast<double>();
  const PlanResult plan = hmd.plan(request);
  ASSERT_EQ(plan.candidate_value.size(), 4U);
  ASSERT_EQ(plan.levels.size(), 2U);
  ASSERT_EQ(plan.levels[0].states.cols(), 11);
  ASSERT_EQ(plan.dense.rows(), 29);
  ASSERT_EQ(plan.dense.cols(), 11);
  EXPECT_LT((plan.dense.row(0).transpose() - request.start).norm(), 1e-4);
  for (int k = 0; k < 8; ++k) {
    EXPECT_LT((plan.dense.row(Eigen::Index{4} * k) - plan.levels[0].states.row(k)).norm(), 1e-4)
        << k;
  }
  // Actions without an inverse-dynamics head: the dense level's, one per step between states.
  ASSERT_EQ(plan.actions.rows(), 28);
  ASSERT_EQ(plan.actions.cols(), 3);
  EXPECT_TRUE(plan.actions.allFinite());
  EXPECT_GT(plan.actions.cwiseAbs().maxCoeff(), 0.0);
  const PlanResult with_idm = planner("value", true).plan(request);
  EXPECT_EQ(with_idm.actions, plan.actions);
  EXPECT_EQ(with_idm.dense, plan.dense);

  // The closed loop acts through the plan's actions, replanning every step.
  const auto env = scene->makeEnv();
  env->reset(hmd_sim::ResetRequest{0, std::nullopt, std::nullopt});
  ClosedLoop loop([&](const PlanRequest& r) { return hmd.plan(r); }, scene,
                  ReplanSchedule{1, 2, 26},
                  std::make_unique<PlanActionController>(env->actionBounds()));
  PlanRequest first = request;
  first.start = env->observation();
  loop.begin(first);
  for (int t = 0; t < 3; ++t) {
    const Eigen::VectorXd action = loop.act(env->observation());
    ASSERT_EQ(action.size(), 3);
    EXPECT_TRUE(action.allFinite());
    env->step(action);
  }
  EXPECT_EQ(loop.replans(), 2);

  // A states-only value head cannot score windows with actions; the message says so.
  try {
    planner("states_value", false);
    FAIL() << "expected the states-only value head to be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("stride 4, with actions"), std::string::npos) << e.what();
  }
  // A warm start cannot rebuild the jumpy level's actions: refused, naming the field.
  PlanRequest warm = request;
  warm.warm_start.levels = plan.levels;
  warm.warm_start.actions = plan.actions;
  warm.warm_start.steps_executed = 1;
  warm.warm_start.noise = 0.5;
  try {
    hmd.plan(warm);
    FAIL() << "expected the warm start to be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("warm_start"), std::string::npos) << e.what();
  }
}

// Hierarchical Diffuser's return planning: a value head of the high model's windows (8 states
// 4 steps apart) guides the high level over its whole window; the low model fills each segment.
TEST_F(ValueGuidanceTest, HdReturnObjectiveGuidesTheHighLevelOverItsWholeWindow) {
  const auto records = expertHopper(5);
  const TrajectoryDataset dataset(records, Normalizer::Kind::kGaussian);
  const Provenance provenance{"hopper", dataset.obsDim(), dataset.actionDim(), {}, "test", {}};
  auto train_states = [&](const std::string& out, WindowSpec window, std::vector<int> pinned) {
    DiffusionObjective objective(dataset, UNetConfig{11, 16, {1, 2}, 5, 0},
                                 DiffusionConfig{20, false, false, 0, 1.0},
                                 {{0, window, {std::move(pinned)}}}, ConditionMode::kStart, 4);
    Trainer(objective, dataset.normalizer(), toyTrainer(20), provenance, (dir_ / out).string())
        .run(false);
  };
  train_states("high", WindowSpec{8, 4, false}, {0});
  train_states("low", WindowSpec{6, 1, false}, {0, 4});
  ValueObjective value_objective(dataset, jumpyHopperValue(), 20, ValueTargetConfig{}, 3);
  Trainer(value_objective, dataset.normalizer(), toyTrainer(20), provenance,
          (dir_ / "value").string())
      .run(false);
  const auto scene = hmd_sim::makeSceneAdapter("hopper");
  HierarchicalPlanner hd(scene, loadDiffusionModel((dir_ / "high").string()),
                         loadDiffusionModel((dir_ / "low").string()), std::nullopt, 4, 6,
                         SamplerSettings{"ddpm", 20, 0.0}, 4,
                         loadValueModel((dir_ / "value").string()), GuideSettings{});
  EXPECT_TRUE(hd.maximisesReturn());
  PlanRequest request;
  request.objective = "return";
  request.start =
      Eigen::Map<const Eigen::VectorXf>(records.front().observationAt(0), 11).cast<double>();
  const PlanResult plan = hd.plan(request);
  ASSERT_EQ(plan.candidate_value.size(), 4U);
  ASSERT_EQ(plan.levels.size(), 2U);
  // The whole high window (7 segments, not the goal's top_intervals 6), filled densely.
  EXPECT_EQ(plan.levels[0].states.rows(), 8);
  ASSERT_EQ(plan.dense.rows(), 29);
  EXPECT_LT((plan.dense.row(0).transpose() - request.start).norm(), 1e-4);
  for (int k = 0; k < 8; ++k) {
    EXPECT_LT((plan.dense.row(Eigen::Index{4} * k) - plan.levels[0].states.row(k)).norm(), 1e-3)
        << k;
  }
  // A replanning decision fills only the kept candidate's first segment.
  request.first_segment_only = true;
  const PlanResult decision = hd.plan(request);
  EXPECT_EQ(decision.candidate_value.size(), 4U);
  EXPECT_EQ(decision.levels[0].states.rows(), 8);
  ASSERT_EQ(decision.dense.rows(), 5);
  EXPECT_LT((decision.dense.row(4) - decision.levels[0].states.row(1)).norm(), 1e-3);
  // A value head of the low model's dense windows is refused.
  try {
    HierarchicalPlanner mismatched(scene, loadDiffusionModel((dir_ / "high").string()),
                                   loadDiffusionModel((dir_ / "low").string()), std::nullopt, 2, 6,
                                   SamplerSettings{"ddpm", 20, 0.0}, 4,
                                   loadValueModel((dir_ / "value").string()), GuideSettings{});
    FAIL() << "expected a value head of another stride to be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("stride 2, states only"), std::string::npos) << e.what();
  }
}
