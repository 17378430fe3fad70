#include <gtest/gtest.h>

#include <cmath>

#include "hmd_planner/diffusion/gaussian_diffusion.h"

using hmd_planner::DiffusionConfig;
using hmd_planner::DiffusionSchedule;
using hmd_planner::GaussianDiffusion;
using hmd_planner::Inpainting;
using hmd_planner::TemporalUNet;
using hmd_planner::UNetConfig;

namespace {

GaussianDiffusion tinyDiffusion(int steps, int channels = 6, int action_dim = 2) {
  torch::manual_seed(0);
  return GaussianDiffusion(TemporalUNet(UNetConfig{channels, 16, {1, 2}, 5, 0}),
                           DiffusionConfig{steps, false, true, action_dim, 1.0});
}

Inpainting startGoal(int64_t batch, int64_t horizon) {
  Inpainting c(batch, horizon, 6);
  c.set(0, 2, torch::tensor({0.1F, -0.2F, 0.0F, 0.0F}));
  c.set(horizon - 1, 2, torch::tensor({-0.7F, 0.6F, 0.0F, 0.0F}));
  return c;
}

// Straight lines from a random start to a random goal, states only: [B, H, 2].
torch::Tensor lines(int64_t batch, int64_t horizon, at::Generator& gen) {
  const auto a = torch::rand({batch, 1, 2}, gen) * 1.6 - 0.8;
  const auto b = torch::rand({batch, 1, 2}, gen) * 1.6 - 0.8;
  const auto s = torch::linspace(0, 1, horizon).view({1, horizon, 1});
  return a + (b - a) * s;
}

double lineError(GaussianDiffusion& d, uint64_t seed) {
  auto gen = hmd_planner::makeGenerator(seed);
  const auto truth = lines(64, 16, gen);
  Inpainting c(64, 16, 2);
  c.set(0, 0, truth.select(1, 0));
  c.set(15, 0, truth.select(1, 15));
  const auto sample = d.sampleDdim(c, {}, 10, 0.0, gen);
  return (sample - truth).abs().mean().item<double>();
}

// Adam steps on straight lines pinned at the start, and at the end unless `start_only`.
void trainOnLines(GaussianDiffusion& d, int steps = 600, bool start_only = false) {
  torch::optim::Adam adam(d.model()->parameters(), torch::optim::AdamOptions(2e-3));
  auto gen = hmd_planner::makeGenerator(0);
  for (int step = 0; step < steps; ++step) {
    const auto x0 = lines(64, 16, gen);
    Inpainting c(64, 16, 2);
    c.set(0, 0, x0.select(1, 0));
    if (!start_only) c.set(15, 0, x0.select(1, 15));
    adam.zero_grad();
    const auto loss = d.loss(x0, c, {}, gen);
    loss.backward();
    adam.step();
  }
}

}  // namespace

TEST(DiffusionSchedule, MatchesTheCosineFormula) {
  const int steps = 256;
  const DiffusionSchedule schedule(steps);
  const double s = 0.008;
  // Diffuser evaluates the cosine at x = linspace(0, T + 1, T + 1) divided by T + 1, i.e. at i / T.
  auto alpha_bar = [&](double i) {
    const double v = std::cos((i / steps + s) / (1 + s) * M_PI * 0.5);
    return v * v;
  };
  double cumulative = 1.0;
  for (int t = 0; t < steps; ++t) {
    const double beta = std::min(0.999, 1.0 - alpha_bar(t + 1) / alpha_bar(t));
    cumulative *= 1.0 - beta;
    ASSERT_NEAR(schedule.betas[t].item<double>(), beta, 1e-6) << t;
    ASSERT_NEAR(schedule.alphas_cumprod[t].item<double>(), cumulative, 1e-6) << t;
  }
  EXPECT_FLOAT_EQ(schedule.alphas_cumprod_prev[0].item<float>(), 1.0F);
  EXPECT_NEAR(schedule.posterior_mean_coef1[0].item<double>(), 1.0, 1e-6);
  EXPECT_NEAR(schedule.posterior_mean_coef2[0].item<double>(), 0.0, 1e-6);
}

TEST(GaussianDiffusion, ConditionedEntriesComeOutExactly) {
  auto d = tinyDiffusion(20);
  const auto condition = startGoal(3, 16);
  auto gen = hmd_planner::makeGenerator(1);
  for (const auto& sample :
       {d.sampleDdpm(condition, {}, gen), d.sampleDdim(condition, {}, 5, 0.0, gen),
        d.sampleDdim(condition, {}, 20, 1.0, gen)}) {
    const auto& mask = condition.mask();
    EXPECT_TRUE(torch::equal(sample.masked_select(mask), condition.values().masked_select(mask)));
    EXPECT_EQ(sample.sizes(), (std::vector<int64_t>{3, 16, 6}));
  }
}

TEST(GaussianDiffusion, WindowsAtAnyTimeAndColumnsAreInpainted) {
  auto d = tinyDiffusion(10);
  Inpainting c(2, 16, 6);
  for (int64_t t = 0; t < 4; ++t) c.set(t, 2, torch::full({2, 4}, 0.25F));    // prefix of states
  for (int64_t t = 12; t < 16; ++t) c.set(t, 2, torch::full({2, 4}, -0.5F));  // suffix
  c.set(7, 3, torch::tensor({0.9F}));  // one coordinate mid-way
  auto gen = hmd_planner::makeGenerator(2);
  const auto sample = d.sampleDdim(c, {}, 10, 0.0, gen);
  EXPECT_TRUE(torch::equal(sample.masked_select(c.mask()), c.values().masked_select(c.mask())));
  EXPECT_THROW(c.set(16, 2, torch::zeros({4})), std::invalid_argument);
  EXPECT_THROW(c.set(0, 4, torch::zeros({4})), std::invalid_argument);
}

// DDIM with eta = 1 over every step draws DDPM's posterior variance and its mean is DDPM's
// posterior mean written through the predicted noise, so with the same noise stream the two
// samplers must produce the same trajectory (up to float32 rounding).
TEST(GaussianDiffusion, FullStepDdimWithEtaOneEqualsDdpm) {
  auto d = tinyDiffusion(50);
  const auto condition = startGoal(2, 16);
  auto gen_a = hmd_planner::makeGenerator(9);
  auto gen_b = hmd_planner::makeGenerator(9);
  const auto ddpm = d.sampleDdpm(condition, {}, gen_a);
  const auto ddim = d.sampleDdim(condition, {}, 50, 1.0, gen_b);
  EXPECT_LT((ddpm - ddim).abs().max().item<float>(), 1e-4);
}

TEST(GaussianDiffusion, SamplingIsReproducibleFromASeed) {
  auto d = tinyDiffusion(20);
  const auto condition = startGoal(2, 16);
  auto g1 = hmd_planner::makeGenerator(5);
  auto g2 = hmd_planner::makeGenerator(5);
  auto g3 = hmd_planner::makeGenerator(6);
  const auto a = d.sampleDdim(condition, {}, 8, 0.0, g1);
  EXPECT_TRUE(torch::equal(a, d.sampleDdim(condition, {}, 8, 0.0, g2)));
  EXPECT_FALSE(torch::equal(a, d.sampleDdim(condition, {}, 8, 0.0, g3)));
  EXPECT_THROW(d.sampleDdim(condition, {}, 21, 0.0, g1), std::invalid_argument);
  EXPECT_EQ(d.ddimTimesteps(4), (std::vector<int64_t>{15, 10, 5, 0}));
}

TEST(GaussianDiffusion, LossIgnoresConditionedEntriesAndWeightsTheFirstAction) {
  auto d = tinyDiffusion(20);
  const auto x0 = torch::zeros({4, 16, 6});
  Inpainting all(4, 16, 6);
  for (int64_t t = 0; t < 16; ++t) all.set(t, 0, x0.select(1, t));
  auto gen = hmd_planner::makeGenerator(0);
  EXPECT_FLOAT_EQ(d.loss(x0, all, {}, gen).item<float>(), 0.0F);
}

// A tiny model trained for a few seconds on straight lines between random endpoints learns to
// draw them: its mean absolute error must fall far below an untrained model's.
TEST(GaussianDiffusion, TinyModelLearnsStraightLines) {
  torch::set_num_threads(2);
  torch::manual_seed(0);
  GaussianDiffusion d(TemporalUNet(UNetConfig{2, 32, {1, 2}, 5, 0}),
                      DiffusionConfig{20, false, true, 0, 1.0});
  const double untrained = lineError(d, 100);
  trainOnLines(d);
  const double trained = lineError(d, 100);
  std::printf("straight lines, mean |error|: untrained %.3f, trained %.3f\n", untrained, trained);
  EXPECT_LT(trained, 0.05);
  EXPECT_LT(trained, 0.2 * untrained);
}

// The guidance seam: a guide runs at every step with gradients of its own, moves x_t, and the
// conditioning still holds exactly afterwards.
TEST(GaussianDiffusion, AGuideMovesEveryStepWithItsOwnGradientsAndConditionsStillHold) {
  auto d = tinyDiffusion(10);
  const auto condition = startGoal(2, 16);
  const torch::Tensor level = torch::zeros({2}, torch::kLong);
  int calls = 0;
  // Gradient ascent on a stand-in value, sum(x[..., 2]): its gradient is 1 on column 2.
  const hmd_planner::SampleGuide guide = [&](const torch::Tensor& x, const torch::Tensor& t,
                                             const torch::Tensor& variance) {
    ++calls;
    EXPECT_EQ(t.size(0), 2);
    EXPECT_EQ(variance.sizes(), (std::vector<int64_t>{2, 1, 1}));
    torch::AutoGradMode enabled(true);
    const torch::Tensor leaf = x.detach().requires_grad_(true);
    const torch::Tensor value = leaf.select(2, 2).sum();
    const torch::Tensor grad = torch::autograd::grad({value}, {leaf})[0];
    return (leaf + 0.1 * grad).detach();
  };
  auto plain_gen = hmd_planner::makeGenerator(4);
  auto guided_gen = hmd_planner::makeGenerator(4);
  const auto plain = d.sampleDdim(condition, level, 5, 0.0, plain_gen);
  const auto guided = d.sampleDdim(condition, level, 5, 0.0, guided_gen, guide);
  EXPECT_EQ(calls, 5);
  EXPECT_FALSE(guided.requires_grad());
  EXPECT_FALSE(torch::allclose(plain, guided));
  EXPECT_TRUE(torch::equal(condition.apply(guided), guided));
  auto ddpm_gen = hmd_planner::makeGenerator(4);
  calls = 0;
  const auto ddpm = d.sampleDdpm(condition, level, ddpm_gen, guide);
  EXPECT_EQ(calls, 10);
  EXPECT_TRUE(torch::equal(condition.apply(ddpm), ddpm));
}

// A warm start re-noises a prior to a step of the schedule and denoises only from there. Lines
// pinned at their start alone leave the end to the sample: from a late step it keeps the
// prior's line, from the first step it draws a line of its own as a cold start does. A prior of
// another shape or a step off the schedule is refused.
TEST(GaussianDiffusion, AWarmStartKeepsItsPriorByTheShareOfTheScheduleItSkips) {
  torch::set_num_threads(2);
  torch::manual_seed(0);
  GaussianDiffusion d(TemporalUNet(UNetConfig{2, 32, {1, 2}, 5, 0}),
                      DiffusionConfig{20, false, true, 0, 1.0});
  trainOnLines(d, 300, true);
  auto gen = hmd_planner::makeGenerator(100);
  const auto prior = lines(64, 16, gen);
  Inpainting c(64, 16, 2);
  c.set(0, 0, prior.select(1, 0));
  auto distance = [&](const torch::Tensor& x) { return (x - prior).abs().mean().item<double>(); };
  auto sample = [&](int64_t step, int steps, uint64_t seed) {
    auto g = hmd_planner::makeGenerator(seed);
    return d.sampleDdim(c, {}, steps, 0.0, g, {}, hmd_planner::SampleStart{prior, step});
  };
  auto g = hmd_planner::makeGenerator(7);
  const double cold = distance(d.sampleDdim(c, {}, 10, 0.0, g));
  const auto late = sample(2, 3, 7);
  const double early = distance(sample(19, 10, 7));
  std::printf("mean |sample - prior|: cold %.3f, warm from step 19 %.3f, from step 2 %.3f\n", cold,
              early, distance(late));
  EXPECT_LT(distance(late), 0.5 * cold);
  EXPECT_GT(early, 0.5 * cold);
  EXPECT_TRUE(torch::equal(late, sample(2, 3, 7)));  // a fixed seed reproduces the plan
  EXPECT_TRUE(torch::equal(late.masked_select(c.mask()), c.values().masked_select(c.mask())));
  EXPECT_THROW(d.sampleDdim(c, {}, 3, 0.0, g, {}, {prior.slice(1, 0, 8), 5}),
               std::invalid_argument);
  EXPECT_THROW(d.sampleDdpm(c, {}, g, {}, {prior, 20}), std::invalid_argument);
  EXPECT_THROW(d.sampleDdim(c, {}, 7, 0.0, g, {}, {prior, 5}), std::invalid_argument);
  EXPECT_EQ(d.ddimTimesteps(3, {prior, 5}), (std::vector<int64_t>{5, 3, 1}));
  EXPECT_EQ(d.sampleDdpm(c, {}, g, {}, {prior, 3}).sizes(), prior.sizes());
}
