#include <gtest/gtest.h>

#include "hmd_planner/diffusion/mlp_heads.h"
#include "hmd_planner/diffusion/temporal_unet.h"
#include "hmd_planner/diffusion/training_mish.h"

using hmd_planner::TemporalUNet;
using hmd_planner::UNetConfig;
using namespace hmd_planner;

TEST(TemporalUNet, KeepsShapeForEveryAcceptedLength) {
  torch::manual_seed(0);
  TemporalUNet net(UNetConfig{6, 32, {1, 4, 8}, 5, 0});
  for (int64_t horizon : {4, 16, 32, 128, 384}) {
    const auto x = torch::randn({3, horizon, 6});
    const auto y = net->forward(x, torch::tensor({0, 5, 255}));
    EXPECT_EQ(y.sizes(), x.sizes()) << horizon;
  }
}

TEST(TemporalUNet, RejectsLengthsItCannotTakeAndNamesTheNearestOnes) {
  TemporalUNet net(UNetConfig{6, 32, {1, 4, 8}, 5, 0});
  EXPECT_EQ(net->lengthMultiple(), 4);
  try {
    net->forward(torch::randn({1, 26, 6}), torch::tensor({0}));
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("multiples of 4"), std::string::npos) << what;
    EXPECT_NE(what.find("24 or 28"), std::string::npos) << what;
  }
  EXPECT_THROW(net->forward(torch::randn({1, 16, 5}), torch::tensor({0})), std::invalid_argument);
}

TEST(TemporalUNet, MatchesDiffusersParameterCount) {
  // reference/diffusion-planners.md: the Maze2D U-Net (transition 6, mults 1,4,8) has 3,682,118.
  TemporalUNet net(UNetConfig{6, 32, {1, 4, 8}, 5, 0});
  EXPECT_EQ(net->parameterCount(), 3682118);
}

TEST(TemporalUNet, LevelConditioningChangesTheOutputAndChecksRange) {
  torch::manual_seed(0);
  TemporalUNet net(UNetConfig{4, 32, {1, 2}, 5, 3});
  const auto x = torch::randn({2, 8, 4});
  const auto t = torch::tensor({3, 3});
  const auto a = net->forward(x, t, torch::tensor({1, 1}));
  const auto b = net->forward(x, t, torch::tensor({3, 3}));
  EXPECT_GT((a - b).abs().max().item<float>(), 1e-4);
  EXPECT_THROW(net->forward(x, t, torch::tensor({0, 1})), std::invalid_argument);
  EXPECT_THROW(net->forward(x, t, torch::tensor({4, 1})), std::invalid_argument);
  EXPECT_THROW(net->forward(x, t), std::invalid_argument);
}

TEST(TrainingMish, FollowsLibTorchsValuesAndGradientOverTheWholeRange) {
  // Both tails (Mish's large-input branch above 20, underflow below -87) and the bulk between.
  const auto x =
      torch::cat({torch::linspace(-120, 40, 4001), 3 * torch::randn({5000})}).requires_grad_(true);
  const auto upstream = torch::randn({x.numel()});
  const auto expected_x = x.detach().clone().requires_grad_(true);
  const auto expected = torch::mish(expected_x);
  (expected * upstream).sum().backward();
  const auto actual = hmd_planner::trainingMish(x);
  (actual * upstream).sum().backward();
  EXPECT_LT((actual - expected).abs().max().item<float>(),
            2e-6f * (1 + expected.abs().max().item<float>()));
  EXPECT_LT((x.grad() - expected_x.grad()).abs().max().item<float>(),
            2e-6f * (1 + expected_x.grad().abs().max().item<float>()));
  // Non-float32 input goes to LibTorch's kernel.
  const auto doubles = torch::linspace(-5, 5, 11, torch::kFloat64);
  EXPECT_TRUE(torch::equal(hmd_planner::trainingMish(doubles), torch::mish(doubles)));
}

TEST(TemporalUNet, TrainModeGivesEvalModesOutputAndGradient) {
  // A training forward swaps LibTorch's Mish for trainingMish; nothing else differs between
  // modes, and without gradients train mode keeps LibTorch's bits.
  torch::manual_seed(0);
  TemporalUNet net(UNetConfig{4, 32, {1, 2, 4}, 5, 3});
  const auto x = torch::randn({8, 40, 4});
  const auto t = torch::randint(0, 256, {8}, torch::kLong);
  const auto levels = torch::randint(1, 4, {8}, torch::kLong);
  auto lossAndGradients = [&](bool train) {
    net->train(train);
    net->zero_grad();
    const auto loss = net->forward(x, t, levels).square().mean();
    loss.backward();
    std::vector<torch::Tensor> grads;
    for (const auto& p : net->parameters()) grads.push_back(p.grad().clone());
    return std::make_pair(loss.item<float>(), grads);
  };
  {
    torch::NoGradGuard no_grad;
    net->train(false);
    const auto eval_out = net->forward(x, t, levels);
    net->train(true);
    EXPECT_TRUE(torch::equal(net->forward(x, t, levels), eval_out));
  }
  const auto [eval_loss, eval_grads] = lossAndGradients(false);
  const auto [train_loss, train_grads] = lossAndGradients(true);
  EXPECT_NEAR(train_loss, eval_loss, 1e-5 * eval_loss);
  // Different kernels: were the swap lost, the two would agree to the bit.
  EXPECT_FALSE(torch::equal(train_grads.front(), eval_grads.front()));
  for (size_t i = 0; i < eval_grads.size(); ++i) {
    const float scale = eval_grads[i].abs().max().item<float>();
    EXPECT_LT((train_grads[i] - eval_grads[i]).abs().max().item<float>(), 1e-4f * (scale + 1e-6f))
        << "parameter " << i;
  }
}

TEST(MlpHeads, DepthPredictorHasThreeLayersOf256) {
  hmd_planner::Mlp depth(hmd_planner::depthPredictorConfig(2, 6));
  const auto logits = depth->forward(torch::randn({5, 4}));
  EXPECT_EQ(logits.sizes(), (std::vector<int64_t>{5, 6}));
  int linear = 0;
  for (const auto& m : depth->modules(false)) {
    if (dynamic_cast<torch::nn::LinearImpl*>(m.get()) != nullptr) ++linear;
  }
  EXPECT_EQ(linear, 3);
  EXPECT_THROW(depth->forward(torch::randn({5, 3})), std::invalid_argument);
}

// bf16 arithmetic stays within bfloat16's ~3 significant digits of the float32 forward (the
// transposed convolutions included: LibTorch 1.13's own bf16 conv_transpose1d gets the shape
// wrong), and its gradients reach the float32 weights.
TEST(TemporalUNet, Bf16ForwardFollowsFp32AndTrainsFloat32Weights) {
  torch::manual_seed(0);
  TemporalUNet net(UNetConfig{4, 32, {1, 2, 4}, 5, 3});
  const torch::Tensor x = torch::randn({8, 28, 4});
  const torch::Tensor t = torch::randint(0, 256, {8}, torch::kLong);
  const torch::Tensor level = torch::randint(1, 4, {8}, torch::kLong);
  const torch::Tensor reference = net->forward(x, t, level);
  net->setPrecision(Precision::kBFloat16);
  EXPECT_EQ(net->precision(), Precision::kBFloat16);
  const torch::Tensor mixed = net->forward(x, t, level);
  ASSERT_EQ(mixed.sizes(), reference.sizes());
  EXPECT_EQ(mixed.scalar_type(), torch::kFloat32);
  const double relative = ((mixed - reference).norm() / reference.norm()).item<double>();
  // With bf16 units the products accumulate in float32 (measured under 1%); a CPU without them
  // (AMD EPYC, AVX2) takes oneDNN's emulation, measured 7.8% here.
  EXPECT_LT(relative, cpuHasNativeBf16() ? 0.02 : 0.12);
  EXPECT_GT(relative, 0.0) << "bf16 changed nothing: the casts are not in the path";
  mixed.square().mean().backward();
  for (const auto& p : net->parameters()) {
    ASSERT_TRUE(p.grad().defined());
    EXPECT_EQ(p.grad().scalar_type(), torch::kFloat32);
  }
}

TEST(Precision, ParsesItsTwoNamesAndRejectsOthersByName) {
  EXPECT_EQ(parsePrecision("fp32", "x"), Precision::kFloat32);
  EXPECT_EQ(parsePrecision("bf16", "x"), Precision::kBFloat16);
  EXPECT_STREQ(precisionName(Precision::kBFloat16), "bf16");
  try {
    parsePrecision("half", "planner.yaml");
    ADD_FAILURE() << "accepted half";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "planner.yaml: expected precision fp32 or bf16, got 'half'");
  }
}

TEST(MlpHeads, Bf16LinearLayersFollowFp32) {
  torch::manual_seed(0);
  Mlp mlp(inverseDynamicsConfig(4, 2));
  const torch::Tensor x = torch::randn({32, 8});
  const torch::Tensor reference = mlp->forward(x);
  mlp->setPrecision(Precision::kBFloat16);
  const torch::Tensor mixed = mlp->forward(x);
  EXPECT_LT(((mixed - reference).norm() / reference.norm()).item<double>(), 0.02);
}
