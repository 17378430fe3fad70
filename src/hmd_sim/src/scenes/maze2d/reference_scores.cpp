#include "hmd_sim/scenes/maze2d/reference_scores.h"

#include <atomic>
#include <cmath>
#include <mutex>
#include <random>
#include <vector>

#include "hmd_sim/scenes/maze2d/maze2d_env.h"
#include "hmd_sim/scenes/maze2d/waypoint_controller.h"
#include "hmd_sim/worker_pool.h"

namespace hmd_sim {
namespace {

ReturnEstimate summarize(const std::vector<double>& returns) {
  ReturnEstimate estimate;
  estimate.episodes = static_cast<int>(returns.size());
  if (returns.empty()) return estimate;
  for (double r : returns) estimate.mean += r;
  estimate.mean /= static_cast<double>(returns.size());
  if (returns.size() > 1) {
    double var = 0.0;
    for (double r : returns) var += (r - estimate.mean) * (r - estimate.mean);
    var /= static_cast<double>(returns.size() - 1);
    estimate.stderr_ = std::sqrt(var / static_cast<double>(returns.size()));
  }
  return estimate;
}

double runEpisode(Maze2dEnv& env, bool expert, uint64_t seed) {
  std::mt19937_64 rng(seed);
  env.reset(ResetRequest{seed, std::nullopt, std::nullopt});
  WaypointController controller(env.layout());
  controller.setTarget(env.observation().head<2>(), env.goal(), rng);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  double total = 0.0;
  for (int t = 0; t < env.episodeSteps(); ++t) {
    Eigen::Vector2d action;
    if (expert) {
      action = controller.action(env.observation());
    } else {
      const double ax = uniform(rng);
      const double ay = uniform(rng);
      action = Eigen::Vector2d(ax, ay);
    }
    total += env.step(action).reward;
  }
  return total;
}

}  // namespace

ReferenceEstimate estimateReferenceScores(const Maze2dSpec& spec, int episodes, uint64_t seed,
                                          int threads, const std::function<void(int)>& progress) {
  std::vector<double> expert(static_cast<size_t>(episodes));
  std::vector<double> random(static_cast<size_t>(episodes));
  std::atomic<int> next{0};
  std::atomic<int> finished{0};
  std::mutex report;
  // A MuJoCo error in one episode stops every worker and reaches the caller.
  runWorkers(threads, [&](int /*worker*/) {
    Maze2dEnv env(spec);
    for (int e = next++; e < episodes; e = next++) {
      const uint64_t episode_seed = seed * 1000003ULL + static_cast<uint64_t>(e);
      expert[static_cast<size_t>(e)] = runEpisode(env, true, episode_seed);
      random[static_cast<size_t>(e)] = runEpisode(env, false, episode_seed);
      const int done = ++finished;
      if (progress) {
        std::lock_guard<std::mutex> lock(report);
        progress(done);
      }
    }
  });
  return {summarize(random), summarize(expert)};
}

}  // namespace hmd_sim
