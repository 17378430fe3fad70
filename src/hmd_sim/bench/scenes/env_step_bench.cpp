// Env::step against bare mj_step calls (frame skip of them) on the same compiled model, plus the
// ratio of the two rates measured in this one run: `hmd_sim_bench [--benchmark_* flags]`.
// The ratio (raw time / env time per control step) is the share of an Env step spent in the
// physics itself; the goal is >= 0.9.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <random>

#include "hmd_sim/scenes/locomotion/locomotion_env.h"
#include "hmd_sim/scenes/maze2d/maze2d_env.h"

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
  env.reset(
      hmd_sim::ResetRequest{0, Eigen::Vector2d(1.0, 1.0), std::nullopt, /*time_limit=*/false});
  std::mt19937_64 rng(0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd action(2);
  for (auto _ : state) {
    action << uniform(rng), uniform(rng);
    benchmark::DoNotOptimize(env.step(action));
  }
  state.SetItemsProcessed(state.iterations());
}

// One control step of a locomotion scene as bare MuJoCo: frame-skip mj_step calls under a random
// ctrl, restarting from the initial pose whenever the walker is down, as the Env bench does.
void rawLocomotionStep(benchmark::State& state, const char* scene) {
  const hmd_sim::LocomotionEnv env(scene);
  const mjModel* model = env.model();
  mjData* data = mj_makeData(model);
  std::mt19937_64 rng(0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (auto _ : state) {
    for (int i = 0; i < model->nu; ++i) data->ctrl[i] = uniform(rng);
    for (int k = 0; k < env.frameSkip(); ++k) mj_step(model, data);
    if (data->qpos[1] < 0.8) mj_resetData(model, data);
  }
  mj_deleteData(data);
  state.SetItemsProcessed(state.iterations());
}

void envLocomotionStep(benchmark::State& state, const char* scene) {
  hmd_sim::LocomotionEnv env(scene);
  std::mt19937_64 rng(0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd action(env.actionDim());
  uint64_t episode = 0;
  for (auto _ : state) {
    for (int i = 0; i < action.size(); ++i) action[i] = uniform(rng);
    if (env.step(action).done()) env.reset(hmd_sim::ResetRequest{++episode, {}, {}});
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
    for (const char* scene : {"maze2d-large", "maze2d-xxlarge", "hopper", "walker2d"}) {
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

BENCHMARK_CAPTURE(rawLocomotionStep, hopper, "hopper")->Name("raw_mj_step/hopper");
BENCHMARK_CAPTURE(envLocomotionStep, hopper, "hopper")->Name("env_step/hopper");
BENCHMARK_CAPTURE(rawLocomotionStep, walker2d, "walker2d")->Name("raw_mj_step/walker2d");
BENCHMARK_CAPTURE(envLocomotionStep, walker2d, "walker2d")->Name("env_step/walker2d");

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.printRatios();
  benchmark::Shutdown();
  return 0;
}
