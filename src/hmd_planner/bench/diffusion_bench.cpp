// Diffusion-core benchmarks: denoiser forward latency over batch x length, the data pipeline's
// cost relative to the bare forward/backward of the same batch, and training steps/s of every
// shipped recipe in fp32 and bf16 at one and two threads.
// `hmd_diffusion_bench [--benchmark_filter=...]`; ratios print after the table.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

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

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  printPipelineOverhead();
  printTrainingThroughput(1);
  printTrainingThroughput(2);
  benchmark::Shutdown();
  return 0;
}
