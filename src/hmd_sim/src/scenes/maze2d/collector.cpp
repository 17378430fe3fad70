#include "hmd_sim/scenes/maze2d/collector.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <optional>
#include <random>
#include <stdexcept>
#include <thread>

#include "hmd_sim/scenes/maze2d/maze2d_env.h"
#include "hmd_sim/scenes/maze2d/waypoint_controller.h"
#include "hmd_sim/seeding.h"
#include "hmd_sim/worker_pool.h"

namespace hmd_sim {
namespace {

Eigen::Vector2d jitteredCentre(const Cell& cell, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> jitter(-0.1, 0.1);
  const double dx = jitter(rng);
  const double dy = jitter(rng);
  return cellCenter(cell) + Eigen::Vector2d(dx, dy);
}

class ExpertRollout {
 public:
  ExpertRollout(Maze2dEnv& env, const CollectConfig& config, std::mt19937_64& rng)
      : env_(env), controller_(env.layout()), config_(config), rng_(rng), noise_(0.0, 1.0) {}

  bool aim(const Eigen::Vector2d& goal) {
    goal_ = goal;
    return controller_.setTarget(env_.observation().head<2>(), goal, rng_);
  }

  //! Appends the current state and the expert's action there; returns true on arrival (the
  //! action is then recorded but not applied, so the state ends the trajectory).
  bool record(TrajectoryRecord& out) {
    const Eigen::Vector4d obs = env_.observation();
    Eigen::Vector2d action = controller_.action(obs);
    if (config_.action_noise > 0.0) {
      const double nx = noise_(rng_);
      const double ny = noise_(rng_);
      action += config_.action_noise * Eigen::Vector2d(nx, ny);
      action = action.cwiseMax(-1.0).cwiseMin(1.0);
    }
    out.observations.insert(out.observations.end(), obs.data(), obs.data() + 4);
    out.actions.push_back(static_cast<float>(action.x()));
    out.actions.push_back(static_cast<float>(action.y()));
    if (controller_.done(obs)) return true;
    env_.step(action);
    return false;
  }

  const Eigen::Vector2d& goal() const { return goal_; }

 private:
  Maze2dEnv& env_;
  WaypointController controller_;
  const CollectConfig& config_;
  std::mt19937_64& rng_;
  std::normal_distribution<double> noise_;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
};

TrajectoryRecord emptyRecord(const CollectConfig& config, TrajectorySource source) {
  TrajectoryRecord record;
  record.scene = config.scene;
  record.obs_dim = 4;
  record.action_dim = 2;
  record.source = source;
  record.seed = config.seed;
  return record;
}

// One attempt of a base trajectory; empty if the expert's arrival time falls outside the window.
std::optional<TrajectoryRecord> baseAttempt(Maze2dEnv& env, const CollectConfig& config,
                                            uint64_t attempt) {
  std::mt19937_64 rng(mixSeed(config.seed, attempt));
  env.reset(ResetRequest{rng(), std::nullopt, std::nullopt, /*time_limit=*/false});
  const MazeLayout& layout = env.layout();
  const Eigen::Vector4d start = env.observation();
  const std::vector<int> dist = layout.distancesFrom(cellAt(start.x(), start.y()));
  std::vector<Cell> goals;
  for (size_t i = 0; i < dist.size(); ++i) {
    if (dist[i] >= 1 && dist[i] <= config.base_max_cells) goals.push_back(layout.freeCells()[i]);
  }
  if (goals.empty()) return std::nullopt;
  std::uniform_int_distribution<size_t> pick(0, goals.size() - 1);
  const Cell goal_cell = goals[pick(rng)];
  ExpertRollout rollout(env, config, rng);
  if (!rollout.aim(jitteredCentre(goal_cell, rng))) return std::nullopt;
  TrajectoryRecord record = emptyRecord(config, TrajectorySource::kBase);
  for (int t = 0; t < config.base_max_length; ++t) {
    if (rollout.record(record)) {
      if (t + 1 < config.base_min_length) return std::nullopt;
      setSparseGoalRewards(record, rollout.goal());
      return record;
    }
  }
  return std::nullopt;
}

std::vector<TrajectoryRecord> collectBase(const CollectConfig& config,
                                          const CollectProgress& progress) {
  constexpr uint64_t kBatch = 2048;
  const int threads = std::max(1, config.threads);
  std::vector<std::unique_ptr<Maze2dEnv>> envs;
  envs.reserve(static_cast<size_t>(threads));
  for (int i = 0; i < threads; ++i) envs.push_back(std::make_unique<Maze2dEnv>(config.scene));
  std::vector<TrajectoryRecord> out;
  int64_t collected = 0;
  for (uint64_t first = 0; collected < config.transitions; first += kBatch) {
    std::vector<std::optional<TrajectoryRecord>> batch(kBatch);
    std::atomic<uint64_t> next{0};
    runWorkers(threads, [&](int w) {
      for (uint64_t i = next++; i < kBatch; i = next++) {
        batch[i] = baseAttempt(*envs[static_cast<size_t>(w)], config, first + i);
      }
    });
    size_t accepted_in_batch = 0;
    for (auto& attempt : batch) {
      if (!attempt || collected >= config.transitions) continue;
      attempt->id = out.size();
      collected += attempt->length();
      out.push_back(std::move(*attempt));
      ++accepted_in_batch;
    }
    if (first > 16 * kBatch && out.empty()) {
      throw std::runtime_error(
          "collect: no base trajectory of " + std::to_string(config.base_min_length) + "-" +
          std::to_string(config.base_max_length) + " steps found in scene " + config.scene);
    }
    if (progress) progress(collected);
  }
  return out;
}

// A continuous run: the goal is resampled at every arrival (and after episode_steps without one)
// and the agent is never reset; the stream is cut into one trajectory per arrival.
std::vector<TrajectoryRecord> standardStream(const CollectConfig& config, int stream,
                                             int64_t budget,
                                             const std::function<void(int64_t)>& report) {
  Maze2dEnv env(config.scene);
  std::mt19937_64 rng(mixSeed(config.seed, 0x5354444EULL + static_cast<uint64_t>(stream)));
  env.reset(ResetRequest{rng(), std::nullopt, std::nullopt, /*time_limit=*/false});
  const auto& cells = env.layout().freeCells();
  std::uniform_int_distribution<size_t> pick(0, cells.size() - 1);
  ExpertRollout rollout(env, config, rng);
  auto newGoal = [&] {
    Cell here = cellAt(env.observation().x(), env.observation().y());
    Cell goal = cells[pick(rng)];
    while (goal == here) goal = cells[pick(rng)];
    rollout.aim(jitteredCentre(goal, rng));
  };
  std::vector<TrajectoryRecord> out;
  TrajectoryRecord current = emptyRecord(config, TrajectorySource::kStandard);
  newGoal();
  int64_t recorded = 0;
  int since_goal = 0;
  while (recorded < budget) {
    const bool arrived = rollout.record(current);
    ++recorded;
    ++since_goal;
    const bool last = recorded >= budget;
    if (arrived || last) {
      setSparseGoalRewards(current, rollout.goal());
      out.push_back(std::move(current));
      current = emptyRecord(config, TrajectorySource::kStandard);
      if (!last) newGoal();
      since_goal = 0;
    } else if (since_goal >= env.episodeSteps()) {
      newGoal();
      since_goal = 0;
    }
    if ((recorded & 1023) == 0) report(1024);
  }
  report(recorded & 1023);
  return out;
}

std::vector<TrajectoryRecord> collectStandard(const CollectConfig& config,
                                              const CollectProgress& progress) {
  const int streams = std::max(1, config.standard_streams);
  std::vector<std::vector<TrajectoryRecord>> results(static_cast<size_t>(streams));
  std::atomic<int64_t> done{0};
  std::atomic<int> next{0};
  auto report = [&](int64_t amount) { done += amount; };
  std::atomic<bool> finished{false};
  std::thread reporter([&] {
    while (progress && !finished.load()) {
      progress(done.load());
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  });
  try {
    runWorkers(std::max(1, config.threads), [&](int) {
      for (int s = next++; s < streams; s = next++) {
        const int64_t budget =
            config.transitions / streams + (s < config.transitions % streams ? 1 : 0);
        results[static_cast<size_t>(s)] = standardStream(config, s, budget, report);
      }
    });
  } catch (...) {
    finished = true;
    reporter.join();
    throw;
  }
  finished = true;
  reporter.join();
  std::vector<TrajectoryRecord> out;
  for (auto& stream : results) {
    for (auto& record : stream) {
      record.id = out.size();
      out.push_back(std::move(record));
    }
  }
  if (progress) progress(done.load());
  return out;
}

}  // namespace

CollectKind parseCollectKind(const std::string& text) {
  if (text == "base") return CollectKind::kBase;
  if (text == "standard") return CollectKind::kStandard;
  throw std::invalid_argument("kind: '" + text +
                              "' is not a collection kind, expected base or standard");
}

std::string toString(CollectKind kind) { return kind == CollectKind::kBase ? "base" : "standard"; }

std::vector<TrajectoryRecord> collect(const CollectConfig& config,
                                      const CollectProgress& progress) {
  if (config.transitions <= 0) {
    throw std::invalid_argument("transitions: expected a positive count, got " +
                                std::to_string(config.transitions));
  }
  if (config.base_min_length > config.base_max_length || config.base_max_cells < 1) {
    throw std::invalid_argument("base window: expected 1 <= max cells and min <= max length");
  }
  return config.kind == CollectKind::kBase ? collectBase(config, progress)
                                           : collectStandard(config, progress);
}

}  // namespace hmd_sim
