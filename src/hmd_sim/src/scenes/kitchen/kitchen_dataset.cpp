#include "hmd_sim/scenes/kitchen/kitchen_dataset.h"

#include <algorithm>
#include <atomic>
#include <random>
#include <set>
#include <stdexcept>

#include "hmd_sim/scenes/kitchen/kitchen_env.h"
#include "hmd_sim/seeding.h"
#include "hmd_sim/worker_pool.h"

namespace hmd_sim {
namespace {

constexpr int kSubtasksPerDemo = 4;

int satisfiedCount(const KitchenSpec& spec, const KitchenTaskSet& set, const float* observation) {
  Eigen::VectorXd coordinates(KitchenSpec::kCoordinates);
  for (int i = 0; i < KitchenSpec::kCoordinates; ++i) coordinates[i] = observation[i];
  int count = 0;
  for (const auto& subtask : set.subtasks) count += spec.subtaskSatisfied(subtask, coordinates);
  return count;
}

KitchenDemo runDemo(KitchenEnv& env, const KitchenPoolConfig& config, uint64_t index) {
  KitchenDemo demo;
  demo.sequence = kitchenDemoSequence(config, env.spec(), index);
  const uint64_t seed = mixSeed(config.seed, index);
  env.setTerminateWhenDone(false);
  env.reset(ResetRequest{seed, std::nullopt, std::nullopt, /*time_limit=*/false});
  KitchenDemonstrator demonstrator(env, config.style, splitMix64(seed));
  demo.record.scene = env.name();
  demo.record.id = index;
  demo.record.seed = seed;
  demo.record.source = TrajectorySource::kStandard;
  demo.done = demonstrator.run(demo.sequence, demo.record);
  demo.record.terminated = true;  // D4RL: terminal on each demonstration's last step
  demo.final_observation = env.observation();
  return demo;
}

}  // namespace

std::vector<std::string> kitchenCompleteSequence() {
  return {"microwave", "kettle", "light_switch", "slide_cabinet"};
}

std::vector<std::string> kitchenDemoSequence(const KitchenPoolConfig& config,
                                             const KitchenSpec& spec, uint64_t index) {
  if (config.subtasks.size() < kSubtasksPerDemo) {
    throw std::invalid_argument("subtasks: a demonstration attempts four subtasks, got " +
                                std::to_string(config.subtasks.size()) + " to draw from");
  }
  for (const auto& subtask : config.subtasks) spec.subtask(subtask);  // names known subtasks
  std::mt19937_64 rng(mixSeed(config.seed ^ 0x5EC0ULL, index));
  if (std::uniform_real_distribution<double>(0.0, 1.0)(rng) < config.complete_share) {
    return kitchenCompleteSequence();
  }
  const auto& mixed = spec.taskSet("mixed").subtasks;
  const std::set<std::string> mixed_set(mixed.begin(), mixed.end());
  while (true) {
    std::vector<std::string> pool = config.subtasks;
    std::shuffle(pool.begin(), pool.end(), rng);
    pool.resize(kSubtasksPerDemo);
    if (std::set<std::string>(pool.begin(), pool.end()) != mixed_set) return pool;
  }
}

std::vector<KitchenDemo> collectKitchenPool(const KitchenPoolConfig& config,
                                            const std::function<void(int64_t)>& progress) {
  if (config.transitions < 1) {
    throw std::invalid_argument("transitions: expected at least 1, got " +
                                std::to_string(config.transitions));
  }
  const KitchenSpec spec = loadKitchenSpec("kitchen");
  const int threads = std::max(1, config.threads);
  std::vector<KitchenDemo> pool;
  int64_t steps = 0;
  // Batches of demonstrations run in parallel; the pool keeps them in index order and stops at
  // the first that reaches the target, so the thread count never changes the result.
  const uint64_t batch = static_cast<uint64_t>(threads);
  for (uint64_t first = 0; steps < config.transitions; first += batch) {
    std::vector<KitchenDemo> results(batch);
    std::atomic<uint64_t> next{0};
    runWorkers(threads, [&](int /*worker*/) {
      KitchenEnv env(spec);
      for (uint64_t k = next++; k < batch; k = next++) results[k] = runDemo(env, config, first + k);
    });
    for (auto& demo : results) {
      if (steps >= config.transitions) break;
      steps += demo.record.length();
      pool.push_back(std::move(demo));
    }
    if (progress) progress(steps);
  }
  return pool;
}

std::vector<TrajectoryRecord> kitchenDataset(const std::vector<KitchenDemo>& pool,
                                             const std::string& kind, const KitchenSpec& spec) {
  const KitchenTaskSet& set = spec.taskSet(kind);  // refuses other kinds, listing the sets
  const Eigen::VectorXd goal = spec.goalCoordinates(kind);
  std::vector<TrajectoryRecord> records;
  for (const auto& demo : pool) {
    // D4RL's complete data holds only positive demonstrations of the sequence.
    if (kind == "complete" &&
        (demo.sequence != kitchenCompleteSequence() ||
         std::find(demo.done.begin(), demo.done.end(), false) != demo.done.end())) {
      continue;
    }
    TrajectoryRecord record = demo.record;
    const int length = record.length();
    if (length == 0) continue;
    for (int t = 0; t < length; ++t) {
      float* observation = record.observations.data() + static_cast<size_t>(t) * record.obs_dim;
      for (int i = 0; i < KitchenEnv::kCoordinates; ++i) {
        observation[KitchenEnv::kCoordinates + i] = static_cast<float>(goal[i]);
      }
    }
    std::vector<float> final_observation(
        demo.final_observation.data(),
        demo.final_observation.data() + demo.final_observation.size());
    for (int t = 0; t < length; ++t) {
      const float* next = t + 1 < length ? record.observationAt(t + 1) : final_observation.data();
      record.rewards[t] = static_cast<float>(satisfiedCount(spec, set, next));
    }
    record.goal.assign(goal.data(), goal.data() + goal.size());
    records.push_back(std::move(record));
  }
  return records;
}

bool labelKitchenRewards(TrajectoryRecord& record, const KitchenSpec& spec) {
  // Counted from the observations: a stitched record comes here before it has any rewards, and
  // length() counts rewards.
  if (record.obs_dim != 2 * KitchenEnv::kCoordinates) return false;
  const int steps = static_cast<int>(record.observations.size()) / record.obs_dim;
  if (steps == 0) return false;
  const float* goal_part = record.observations.data() + KitchenEnv::kCoordinates;
  for (const auto& set : spec.task_sets) {
    const Eigen::VectorXd goal = spec.goalCoordinates(set.name);
    bool matches = true;
    for (int i = 0; i < KitchenEnv::kCoordinates && matches; ++i) {
      matches = std::abs(goal_part[i] - goal[i]) < 1e-4;
    }
    if (!matches) continue;
    record.rewards.resize(static_cast<size_t>(steps));
    for (int t = 0; t < steps; ++t) {
      const int next = std::min(t + 1, steps - 1);
      record.rewards[t] = static_cast<float>(satisfiedCount(spec, set, record.observationAt(next)));
    }
    return true;
  }
  return false;
}

}  // namespace hmd_sim
