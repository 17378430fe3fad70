// Env::step against a bare mj_step on the same compiled model, plus the ratio of the two rates
// measured in this one run: `hmd_sim_bench [--benchmark_* flags]`.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <random>

#include "hmd_sim/maze2d_env.h"

namespace {

void rawMjStep(benchmark::State& state, const char* scene) {
  const hmd_sim::Maze2dEnv env(scene);
  mjData* data = mj_makeData(env.model());
  data->qpos[0] = 1.0;
  data->qpos[1] = 1.0;
  std::mt19937_64 rng(0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (auto _ : state) {
    data->ctrl[0] = uniform(rng);
    data->ctrl[1] = uniform(rng);
    mj_step(env.model(), data);
  }
  mj_deleteData(data);
  state.SetItemsProcessed(state.iterations());
}

void envStep(benchmark::State& state, const char* scene) {
  hmd_sim::Maze2dEnv env(scene);
  env.reset(hmd_sim::ResetRequest{0, Eigen::Vector2d(1.0, 1.0), std::nullopt});
  std::mt19937_64 rng(0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd action(2);
  for (auto _ : state) {
    action << uniform(rng), uniform(rng);
    benchmark::DoNotOptimize(env.step(action));
  }
  state.SetItemsProcessed(state.iterations());
}

// Keeps each run's time per step so the ratio can be printed after the table.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) seconds_[run.benchmark_name()] = run.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
  void printRatios() const {
    for (const char* scene : {"maze2d-large", "maze2d-xxlarge"}) {
      const auto raw = seconds_.find(std::string("raw_mj_step/") + scene);
      const auto env = seconds_.find(std::string("env_step/") + scene);
      if (raw == seconds_.end() || env == seconds_.end()) continue;
      std::printf("env_vs_raw_ratio/%s: %.3f  (env %.0f steps/s, raw mj_step %.0f steps/s)\n",
                  scene, raw->second / env->second, 1e9 / env->second, 1e9 / raw->second);
    }
  }

 private:
  std::map<std::string, double> seconds_;
};

}  // namespace

BENCHMARK_CAPTURE(rawMjStep, maze2d - large, "maze2d-large")->Name("raw_mj_step/maze2d-large");
BENCHMARK_CAPTURE(envStep, maze2d - large, "maze2d-large")->Name("env_step/maze2d-large");
BENCHMARK_CAPTURE(rawMjStep, maze2d - xxlarge, "maze2d-xxlarge")
    ->Name("raw_mj_step/maze2d-xxlarge");
BENCHMARK_CAPTURE(envStep, maze2d - xxlarge, "maze2d-xxlarge")->Name("env_step/maze2d-xxlarge");

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.printRatios();
  benchmark::Shutdown();
  return 0;
}
