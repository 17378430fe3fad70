#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "hmd_planner/guidance/lean_value_gradient.h"
#include "hmd_planner/planning/trained_models.h"
#include "shipped_models.h"

using namespace hmd_planner;

namespace {

struct Differences {
  double values = 0.0;    // largest |lean - eager| over the values
  double gradient = 0.0;  // largest |lean - exact| over the gradients, over their largest |.|
  double autograd = 0.0;  // the same for float32 autograd: how far float32 itself rounds here
};

// Lean against the eager forward, and both float32 gradients (lean, autograd) against float64
// autograd, over random windows at several batch sizes. A head whose backward pass cancels much
// (the jumpy value heads on actions) rounds further from the exact gradient in float32 whichever
// way it is computed, so the lean path is held to the exact gradient and to float32's own error.
Differences compare(ValueFunction& value, int n_steps) {
  const ValueConfig& c = value->config();
  std::vector<torch::Tensor> windows, steps, lean_gradients, autograd_gradients;
  Differences worst;
  {
    const LeanValueGradient lean(*value);
    for (int64_t batch : {1, 3, 16}) {
      const torch::Tensor x = torch::randn({batch, c.horizon, c.transition_dim});
      const torch::Tensor t = torch::randint(0, n_steps, {batch}, torch::kLong);
      torch::Tensor input = x.clone().requires_grad_(true);
      const torch::Tensor eager = value->forward(input, t);
      const torch::Tensor autograd = torch::autograd::grad({eager.sum()}, {input})[0];
      const LeanValueGradient::Result fast = lean.evaluate(x, t);
      EXPECT_EQ(fast.values.sizes(), eager.sizes());
      EXPECT_EQ(fast.gradient.sizes(), autograd.sizes());
      worst.values =
          std::max(worst.values, (fast.values - eager.detach()).abs().max().item<double>());
      windows.push_back(x);
      steps.push_back(t);
      lean_gradients.push_back(fast.gradient);
      autograd_gradients.push_back(autograd);
    }
  }
  value->to(torch::kFloat64);
  for (size_t i = 0; i < windows.size(); ++i) {
    torch::Tensor input = windows[i].to(torch::kFloat64).requires_grad_(true);
    const torch::Tensor exact =
        torch::autograd::grad({value->forward(input, steps[i]).sum()}, {input})[0];
    const double scale = std::max(exact.abs().max().item<double>(), 1e-12);
    const auto error = [&](const torch::Tensor& gradient) {
      return (gradient.to(torch::kFloat64) - exact).abs().max().item<double>() / scale;
    };
    worst.gradient = std::max(worst.gradient, error(lean_gradients[i]));
    worst.autograd = std::max(worst.autograd, error(autograd_gradients[i]));
  }
  value->to(torch::kFloat32);
  return worst;
}

}  // namespace

TEST(LeanValueGradient, MatchesAutogradForEveryShippedValueHead) {
  const auto dirs = shippedModelDirs("value");
  ASSERT_GE(dirs.size(), 6u) << "expected the locomotion rows' and Kitchen's value heads";
  for (const auto& dir : dirs) {
    torch::manual_seed(0);
    ValueModel model = loadValueModel(dir.string(), InferencePath::kEager);
    const Differences d = compare(model.value, model.n_steps);
    EXPECT_LT(d.values, 1e-4) << dir;
    EXPECT_LT(d.gradient, std::max(1e-4, 4.0 * d.autograd)) << dir;
    std::printf(
        "lean vs float64 autograd, %s: values %.2e, gradient %.2e of its largest entry (float32 "
        "autograd %.2e)\n",
        dir.string().c_str(), d.values, d.gradient, d.autograd);
  }
}

TEST(LeanValueGradient, MatchesAutogradForOtherShapes) {
  // Odd horizons (lengths that round up when halved), Diffuser's four levels, a narrow kernel
  // and inputs whose channels differ from the first level's (the 1x1 residual convolutions).
  const std::vector<ValueConfig> configs = {
      {14, 32, 1, true, 32, {1, 2, 4, 8}, 5},
      {11, 7, 4, false, 16, {1, 2}, 3},
      {23, 29, 1, true, 32, {1, 4}, 5},
      {32, 8, 1, true, 32, {1, 1, 2}, 5},
  };
  for (const ValueConfig& config : configs) {
    torch::manual_seed(1);
    ValueFunction value(config);
    value->eval();
    const Differences d = compare(value, 20);
    EXPECT_LT(d.values, 1e-4) << "horizon " << config.horizon;
    EXPECT_LT(d.gradient, std::max(1e-4, 4.0 * d.autograd)) << "horizon " << config.horizon;
  }
}

TEST(LeanValueGradient, RefusesWhatTheEagerForwardRefusesWithItsMessages) {
  ValueFunction value(ValueConfig{11, 8, 4, false, 32, {1, 2, 4}, 5});
  const LeanValueGradient lean(*value);
  const auto messageOf = [](const auto& call) {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  // A lambda may not capture a structured binding in C++17: plain pairs.
  const std::vector<std::pair<torch::Tensor, torch::Tensor>> refused = {
      {torch::zeros({2, 9, 11}), torch::zeros({2}, torch::kLong)},
      {torch::zeros({2, 8, 12}), torch::zeros({2}, torch::kLong)},
      {torch::zeros({8, 11}), torch::zeros({1}, torch::kLong)},
      {torch::zeros({2, 8, 11}), torch::zeros({3}, torch::kLong)}};
  for (const auto& input : refused) {
    const std::string eager = messageOf([&] { value->forward(input.first, input.second); });
    EXPECT_NE(eager, "no exception");
    EXPECT_EQ(messageOf([&] { lean.evaluate(input.first, input.second); }), eager);
  }
}

TEST(LeanValueGradient, TheValueModelUsesItUnlessTheInferencePathIsEager) {
  const auto dirs = shippedModelDirs("value");
  ASSERT_FALSE(dirs.empty());
  const ValueModel lean = loadValueModel(dirs.front().string());
  const ValueModel eager = loadValueModel(dirs.front().string(), InferencePath::kEager);
  EXPECT_NE(lean.lean, nullptr);
  EXPECT_EQ(eager.lean, nullptr);
  torch::manual_seed(2);
  const ValueConfig& c = lean.value->config();
  const torch::Tensor x = torch::randn({4, c.horizon, c.transition_dim});
  const torch::Tensor t = torch::randint(0, lean.n_steps, {4}, torch::kLong);
  const torch::Tensor by_hand = lean.gradient(x, t);
  const torch::Tensor by_autograd = eager.gradient(x, t);
  // Both in the value's own units (target_std times the network's gradient).
  EXPECT_LT((by_hand - by_autograd).abs().max().item<double>(),
            1e-4 * by_autograd.abs().max().item<double>());
}
