// Diffusion-core benchmarks: denoiser forward latency over batch x length, the lean U-Net and the
// lean value gradient against LibTorch, the data pipeline's cost relative to the bare
// forward/backward of the same batch, a training step's Mish (LibTorch's against trainingMish),
// and training steps/s of every shipped recipe in fp32 and bf16 at one and two threads.
// `hmd_diffusion_bench [--benchmark_filter=...]`; ratios print after the table.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "hmd_planner/diffusion/lean_unet.h"
#include "hmd_planner/diffusion/precision.h"
#include "hmd_planner/diffusion/training_mish.h"
#include "hmd_planner/guidance/lean_value_gradient.h"
#include "hmd_planner/training/training_objective.h"
#include "hmd_sim/scene_registry.h"

namespace {

using namespace hmd_planner;

constexpr int kThreads = 2;

// Diffuser's Maze2D network: transition 6, dim 32, mults (1, 4, 8) = 3.68M parameters.
TemporalUNet& mazeUNet() {
  static TemporalUNet net = [] {
    torch::manual_seed(0);
    TemporalUNet n(UNetConfig{6, 32, {1, 4, 8}, 5, 0});
    n->eval();
    return n;
  }();
  return net;
}

void denoiserForward(benchmark::State& state) {
  torch::set_num_threads(kThreads);
  torch::NoGradGuard no_grad;
  const auto x = torch::randn({state.range(0), state.range(1), 6});
  const auto t = torch::zeros({state.range(0)}, torch::kLong);
  for (auto _ : state) benchmark::DoNotOptimize(mazeUNet()->forward(x, t));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(denoiserForward)
    ->ArgNames({"batch", "length"})
    ->ArgsProduct({{1, 32, 256}, {16, 32, 128, 384}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.2);

const TrajectoryDataset& benchDataset() {
  static const TrajectoryDataset dataset = [] {
    return TrajectoryDataset(
        hmd_sim::makeSceneAdapter("maze2d-large")->collectDemonstrations(200000, 0, 2),
        Normalizer::Kind::kLimits);
  }();
  return dataset;
}

// The shipped Maze2D recipes (scripts/recipes.sh, src/hmd_pte/config): U-Net dim 32, mults
// (1, 2, 4), batch 64; what differs is the window and whether actions are planned.
struct RecipeShape {
  const char* name;
  int horizon;
  bool include_actions;
  int num_levels;
};
constexpr RecipeShape kRecipes[] = {
    {"hmd", 28, false, 3},      {"hd_high", 28, false, 0},  {"hd_low", 20, false, 0},
    {"diffuser", 384, true, 0}, {"stitcher", 80, false, 0},
};

// Steps per second of one recipe at one precision: Adam over the objective's loss, the trainer's
// inner loop without EMA and logging.
double trainStepsPerSecond(const RecipeShape& recipe, Precision precision, int steps) {
  const TrajectoryDataset& dataset = benchDataset();
  const WindowSpec window{recipe.horizon, 1, recipe.include_actions};
  std::vector<LevelWindow> levels;
  const int n_levels = std::max(1, recipe.num_levels);
  levels.reserve(static_cast<size_t>(n_levels));
  for (int l = 0; l < n_levels; ++l) {
    levels.push_back({recipe.num_levels > 0 ? l + 1 : 0, window, {{0, recipe.horizon - 2}}});
  }
  DiffusionObjective objective(
      dataset, UNetConfig{window.channels(2, 4), 32, {1, 2, 4}, 5, recipe.num_levels},
      DiffusionConfig{256, false, true, recipe.include_actions ? 2 : 0, 1.0}, levels,
      ConditionMode::kStartGoal, 0);
  objective.setPrecision(precision);
  torch::optim::Adam adam(objective.module()->parameters(), torch::optim::AdamOptions(5e-4));
  auto gen = makeGenerator(0);
  auto step = [&] {
    adam.zero_grad();
    objective.loss(64, gen).backward();
    adam.step();
  };
  for (int i = 0; i < 3; ++i) step();  // warm-up: oneDNN builds its kernels on first use
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) step();
  return steps / std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// fp32 and bf16 side by side for every recipe, alternating three times; prints the medians.
void printTrainingThroughput(int threads) {
  torch::set_num_threads(threads);
  for (const RecipeShape& recipe : kRecipes) {
    const int steps = recipe.horizon > 200 ? 6 : 30;
    std::vector<double> fp32;
    std::vector<double> bf16;
    for (int round = 0; round < 3; ++round) {
      fp32.push_back(trainStepsPerSecond(recipe, Precision::kFloat32, steps));
      bf16.push_back(trainStepsPerSecond(recipe, Precision::kBFloat16, steps));
    }
    std::sort(fp32.begin(), fp32.end());
    std::sort(bf16.begin(), bf16.end());
    std::printf(
        "train_steps_per_s %-9s threads %d: fp32 %6.2f  bf16 %6.2f  bf16_speedup %.2f  (batch 64 "
        "x %d states, median of 3)\n",
        recipe.name, threads, fp32[1], bf16[1], bf16[1] / fp32[1], recipe.horizon);
  }
}

// Times the data pipeline (window sampling + conditioning) against forward/backward of the same
// batch, each over the same number of repetitions, and prints the overhead ratio.
void printPipelineOverhead() {
  torch::set_num_threads(kThreads);
  const TrajectoryDataset& dataset = benchDataset();
  WindowSampler sampler(dataset, WindowSpec{128, 1, true}, 0);
  GaussianDiffusion diffusion(TemporalUNet(UNetConfig{6, 32, {1, 4, 8}, 5, 0}),
                              DiffusionConfig{256, false, true, 2, 1.0});
  auto gen = makeGenerator(0);
  const int reps = 20;
  using Clock = std::chrono::steady_clock;
  double data_s = 0.0;
  double model_s = 0.0;
  for (int i = 0; i < reps; ++i) {
    const auto t0 = Clock::now();
    const torch::Tensor x0 = sampler.sample(32);
    const Inpainting condition = conditionFromWindow(x0, 2, ConditionMode::kStartGoal);
    const auto t1 = Clock::now();
    diffusion.loss(x0, condition, {}, gen).backward();
    const auto t2 = Clock::now();
    data_s += std::chrono::duration<double>(t1 - t0).count();
    model_s += std::chrono::duration<double>(t2 - t1).count();
  }
  std::printf(
      "data_pipeline_overhead: %.4f  (windows+conditioning %.3f ms vs forward+backward "
      "%.1f ms per batch of 32 x 128)\n",
      data_s / model_s, 1e3 * data_s / reps, 1e3 * model_s / reps);
}

// Seconds per forward, the best of five runs of `reps` calls (a quiet-machine estimate).
template <typename Forward>
double secondsPerForward(Forward&& forward, int reps) {
  double best = 1e9;
  for (int run = 0; run < 5; ++run) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < reps; ++i) forward();
    best = std::min(
        best,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / reps);
  }
  return best;
}

// A training step's Mish, forward and backward, on one block's activation of the HM-Diffuser
// recipe (batch 64 x 32 channels x 40 states): LibTorch's kernel against trainingMish, which
// every training forward now takes. Prints `training_mish_speedup: <x>`.
void printTrainingMishSpeedup() {
  torch::set_num_threads(1);
  const auto input = torch::randn({64, 32, 40});
  const auto upstream = torch::randn({64, 32, 40});
  auto step = [&](auto&& mish) {
    const auto x = input.detach().requires_grad_(true);
    (mish(x) * upstream).sum().backward();
  };
  const double libtorch =
      secondsPerForward([&] { step([](const auto& x) { return torch::mish(x); }); }, 200);
  const double fused =
      secondsPerForward([&] { step([](const auto& x) { return trainingMish(x); }); }, 200);
  std::printf(
      "training_mish: LibTorch %.3f ms, trainingMish %.3f ms per forward + backward of 64 x 32 x "
      "40 at one thread\ntraining_mish_speedup: %.2f\n",
      1e3 * libtorch, 1e3 * fused, libtorch / fused);
}

// Lean path vs LibTorch eager (1 and 2 threads) on the same weights and inputs, for Diffuser's
// 3.68M U-Net at batch 1 x 16 states (the reference point) and the shipped HM-Diffuser
// layout (1.0M, 4 channels, 28 states) over the batch sizes its planners use. The weights are
// rounded to float16 as every committed model's are (hmd_pack_model), so the lean path reads
// them as halves as it does for the shipped models; the first case is also timed on float32
// weights, the path of a network fresh from training.
void printLeanSpeedup() {
  torch::NoGradGuard no_grad;
  struct Case {
    const char* name;
    UNetConfig config;
    int64_t batch;
    int64_t length;
  };
  const Case cases[] = {
      {"diffuser_3.7M", {6, 32, {1, 4, 8}, 5, 0}, 1, 16},
      {"diffuser_3.7M", {6, 32, {1, 4, 8}, 5, 0}, 1, 384},
      {"hmd_1.0M", {4, 32, {1, 2, 4}, 5, 3}, 1, 28},
      {"hmd_1.0M", {4, 32, {1, 2, 4}, 5, 3}, 3, 28},
      {"hmd_1.0M", {4, 32, {1, 2, 4}, 5, 3}, 8, 28},
      {"hmd_1.0M", {4, 32, {1, 2, 4}, 5, 3}, 26, 28},
      {"stitcher_1.0M", {4, 32, {1, 2, 4}, 5, 0}, 1, 80},
  };
  for (const Case& c : cases) {
    torch::manual_seed(0);
    TemporalUNet net(c.config);
    net->eval();
    const LeanUNet float_lean(*net);
    roundParametersToFloat16(*net);
    const LeanUNet lean(*net);
    const torch::Tensor x = torch::randn({c.batch, c.length, c.config.transition_dim});
    const torch::Tensor t = torch::full({c.batch}, 100, torch::kLong);
    const torch::Tensor level =
        c.config.num_levels > 0 ? torch::ones({c.batch}, torch::kLong) : torch::Tensor();
    const int reps = c.batch * c.length > 200 ? 20 : 100;
    double eager = 1e9;
    int eager_threads = 1;
    for (int threads : {1, 2}) {
      torch::set_num_threads(threads);
      const double s = secondsPerForward([&] { net->forward(x, t, level); }, reps);
      if (s < eager) {
        eager = s;
        eager_threads = threads;
      }
    }
    // The lean path splits its larger products' rows over the threads (lean_unet.cpp): the
    // same choice of one or two threads as eager's.
    double fast = 1e9;
    double fast_one_thread = 1e9;
    int lean_threads = 1;
    for (int threads : {1, 2}) {
      torch::set_num_threads(threads);
      const double s = secondsPerForward([&] { lean.forward(x, t, level); }, reps);
      if (threads == 1) fast_one_thread = s;
      if (s < fast) {
        fast = s;
        lean_threads = threads;
      }
    }
    torch::set_num_threads(1);
    std::printf(
        "unet_forward %-13s batch %2ld x %3ld: eager %.3f ms (best of 1/2 threads: %d), lean "
        "%.3f ms (best of 1/2 threads: %d; 1 thread %.3f ms, %s weights), lean_speedup %.2f\n",
        c.name, static_cast<long>(c.batch), static_cast<long>(c.length), 1e3 * eager, eager_threads,
        1e3 * fast, lean_threads, 1e3 * fast_one_thread, lean.halfWeights() ? "float16" : "float32",
        eager / fast);
    if (&c == &cases[0]) {
      std::printf("unet_batch1_speedup: %.2f\n", eager / fast);
      const double float_fast = secondsPerForward([&] { float_lean.forward(x, t, level); }, reps);
      std::printf("unet_batch1_speedup_float32_weights: %.2f (lean %.3f ms)\n", eager / float_fast,
                  1e3 * float_fast);
    }
  }
}

// The value's gradient for one guide step, by the lean path against autograd on one thread (the
// evaluation's regime: one episode per core), at the value heads the locomotion rows train: the
// jumpy 8-state top level of HD-X and HM-Diffuser-X, Diffuser-X's 32 steps with actions and
// Diffuser's own protocol (four levels, 64 candidates). Prints `value_gradient_speedup: <x>` for
// HM-Diffuser-X's 16 candidates.
void printValueGradientSpeedup() {
  struct Case {
    const char* name;
    ValueConfig config;
    int64_t batch;
  };
  const Case cases[] = {
      {"hmd_x_top", {11, 8, 4, false, 32, {1, 2, 4}, 5}, 1},
      {"hmd_x_top", {11, 8, 4, false, 32, {1, 2, 4}, 5}, 16},
      {"hmd_x_top", {11, 8, 4, false, 32, {1, 2, 4}, 5}, 64},
      {"diffuser_x", {14, 32, 1, true, 32, {1, 2, 4}, 5}, 16},
      {"diffuser_protocol", {14, 32, 1, true, 32, {1, 2, 4, 8}, 5}, 64},
      {"diffuser_protocol", {14, 32, 1, true, 32, {1, 2, 4, 8}, 5}, 256},
  };
  torch::set_num_threads(1);
  for (const Case& c : cases) {
    torch::manual_seed(0);
    ValueFunction value(c.config);
    value->eval();
    const LeanValueGradient lean(*value);
    const torch::Tensor x = torch::randn({c.batch, c.config.horizon, c.config.transition_dim});
    const torch::Tensor t = torch::full({c.batch}, 10, torch::kLong);
    const int reps = c.batch * c.config.horizon > 512 ? 10 : 50;
    const double autograd = secondsPerForward(
        [&] {
          torch::Tensor input = x.clone().requires_grad_(true);
          torch::autograd::grad({value->forward(input, t).sum()}, {input});
        },
        reps);
    const double fast = secondsPerForward([&] { lean.evaluate(x, t); }, reps);
    std::printf(
        "value_gradient %-17s batch %3ld x %2d: autograd %.3f ms, lean %.3f ms (1 thread), "
        "speedup %.2f\n",
        c.name, static_cast<long>(c.batch), c.config.horizon, 1e3 * autograd, 1e3 * fast,
        autograd / fast);
    if (c.batch == 16 && &c == &cases[1]) {
      std::printf("value_gradient_speedup: %.2f\n", autograd / fast);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    printLeanSpeedup();
    printValueGradientSpeedup();
    printPipelineOverhead();
    printTrainingMishSpeedup();
    printTrainingThroughput(1);
    printTrainingThroughput(2);
    benchmark::Shutdown();
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hmd_diffusion_bench: %s\n", e.what());
    return 1;
  }
}
