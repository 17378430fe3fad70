// Diffusion-core benchmarks: denoiser forward latency over batch x length, training throughput,
// and the data pipeline's cost relative to the bare forward/backward of the same batch.
// `hmd_diffusion_bench [--benchmark_filter=...]`; ratios print after the table.
#include <benchmark/benchmark.h>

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

// One optimiser step of Diffuser's recipe at batch 32, horizon 128 (windows from a dataset).
void trainingStep(benchmark::State& state) {
  torch::set_num_threads(kThreads);
  DiffusionObjective objective(benchDataset(), UNetConfig{6, 32, {1, 4, 8}, 5, 0},
                               DiffusionConfig{256, false, true, 2, 1.0},
                               {{0, WindowSpec{128, 1, true}}}, ConditionMode::kStartGoal, 0);
  torch::optim::Adam adam(objective.module()->parameters(), torch::optim::AdamOptions(2e-4));
  auto gen = makeGenerator(0);
  for (auto _ : state) {
    adam.zero_grad();
    objective.loss(32, gen).backward();
    adam.step();
  }
  state.SetItemsProcessed(state.iterations() * 32);
}
BENCHMARK(trainingStep)->Unit(benchmark::kMillisecond)->MinTime(2.0);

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
  benchmark::Shutdown();
  return 0;
}
