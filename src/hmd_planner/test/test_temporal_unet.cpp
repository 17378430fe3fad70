#include <gtest/gtest.h>

#include "hmd_planner/diffusion/mlp_heads.h"
#include "hmd_planner/diffusion/temporal_unet.h"

using hmd_planner::TemporalUNet;
using hmd_planner::UNetConfig;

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
