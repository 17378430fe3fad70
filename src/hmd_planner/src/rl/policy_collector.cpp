#include "hmd_planner/rl/policy_collector.h"

#include <ATen/CPUGeneratorImpl.h>

#include <atomic>
#include <memory>
#include <random>
#include <stdexcept>

#include "hmd_planner/rl/sac_agent.h"
#include "hmd_sim/scene_registry.h"
#include "hmd_sim/seeding.h"
#include "hmd_sim/worker_pool.h"

namespace hmd_planner {
namespace {

void appendRow(std::vector<float>& into, const Eigen::VectorXd& values) {
  for (Eigen::Index i = 0; i < values.size(); ++i) into.push_back(static_cast<float>(values[i]));
}

//! One worker's scene and actor; actors are separate modules, so threads never share autograd
//! state.
class EpisodeRunner {
 public:
  explicit EpisodeRunner(const PolicyCollectConfig& config)
      : config_(config), env_(hmd_sim::makeEnv(config.scene)) {
    if (!config.actor_file.empty()) {
      policy_ = std::make_unique<SacPolicy>(config.actor_file, env_->obsDim(), env_->actionDim(),
                                            config.hidden);
    }
  }

  hmd_sim::TrajectoryRecord run(uint64_t episode) {
    const uint64_t seed = hmd_sim::mixSeed(config_.seed, episode);
    hmd_sim::TrajectoryRecord record;
    record.scene = config_.scene;
    record.id = episode;
    record.obs_dim = env_->obsDim();
    record.action_dim = env_->actionDim();
    record.state_dim = env_->stateDim();
    record.source = hmd_sim::TrajectorySource::kEpisode;
    record.seed = config_.seed;
    Eigen::VectorXd obs = env_->reset(hmd_sim::ResetRequest{seed, std::nullopt, std::nullopt});
    std::mt19937_64 rng(seed ^ 0xA5A5A5A5ULL);
    at::Generator generator = at::make_generator<at::CPUGeneratorImpl>(seed);
    const hmd_sim::Bounds bounds = env_->actionBounds();
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    Eigen::VectorXd action(env_->actionDim());
    while (!env_->done()) {
      if (policy_) {
        const torch::Tensor input =
            torch::from_blob(obs.data(), {1, obs.size()}, torch::kFloat64).to(torch::kFloat32);
        const torch::Tensor out =
            policy_->act(input, config_.deterministic, generator).to(torch::kFloat64).contiguous();
        action = Eigen::Map<const Eigen::VectorXd>(out.data_ptr<double>(), env_->actionDim());
      } else {
        for (int i = 0; i < action.size(); ++i) {
          action[i] = bounds.low[i] + (bounds.high[i] - bounds.low[i]) * uniform(rng);
        }
      }
      appendRow(record.observations, obs);
      appendRow(record.states, env_->state());
      appendRow(record.actions, action);
      const hmd_sim::StepResult result = env_->step(action);
      record.rewards.push_back(static_cast<float>(result.reward));
      obs = result.observation;
    }
    record.terminated = env_->terminated();
    record.truncated = env_->truncated();
    return record;
  }

 private:
  PolicyCollectConfig config_;
  std::unique_ptr<hmd_sim::MujocoEnv> env_;
  std::unique_ptr<SacPolicy> policy_;
};

}  // namespace

std::vector<hmd_sim::TrajectoryRecord> collectPolicyEpisodes(
    const PolicyCollectConfig& config, const std::function<void(int64_t)>& progress) {
  if (hmd_sim::sceneFamily(config.scene) != "locomotion") {
    throw std::invalid_argument("scene: policy collection runs on locomotion scenes, got '" +
                                config.scene + "'");
  }
  if (config.transitions < 1) throw std::invalid_argument("transitions must be positive");
  const int threads = std::max(1, config.threads);
  std::vector<std::unique_ptr<EpisodeRunner>> runners;
  for (int w = 0; w < threads; ++w) runners.push_back(std::make_unique<EpisodeRunner>(config));
  std::vector<hmd_sim::TrajectoryRecord> out;
  int64_t collected = 0;
  const int batch = 4 * threads;
  for (uint64_t first = 0; collected < config.transitions; first += static_cast<uint64_t>(batch)) {
    std::vector<hmd_sim::TrajectoryRecord> results(static_cast<size_t>(batch));
    std::atomic<int> next{0};
    hmd_sim::runWorkers(threads, [&](int w) {
      torch::NoGradGuard no_grad;
      for (int i = next++; i < batch; i = next++) {
        results[static_cast<size_t>(i)] =
            runners[static_cast<size_t>(w)]->run(first + static_cast<uint64_t>(i));
      }
    });
    for (auto& record : results) {
      if (collected >= config.transitions) break;
      const int64_t room = config.transitions - collected;
      if (record.length() > room) {
        // The last episode stops at the budget: neither a fall nor the time limit.
        const auto keep = static_cast<size_t>(room);
        record.observations.resize(keep * static_cast<size_t>(record.obs_dim));
        record.states.resize(keep * static_cast<size_t>(record.state_dim));
        record.actions.resize(keep * static_cast<size_t>(record.action_dim));
        record.rewards.resize(keep);
        record.terminated = record.truncated = false;
      }
      record.id = out.size();
      collected += record.length();
      out.push_back(std::move(record));
    }
    if (progress) progress(collected);
  }
  return out;
}

std::vector<hmd_sim::TrajectoryRecord> episodesFromReplayBuffer(const ReplayBuffer& buffer,
                                                                int64_t transitions,
                                                                const std::string& scene,
                                                                uint64_t seed) {
  if (buffer.added() != buffer.size()) {
    throw std::invalid_argument("the replay buffer has wrapped around (" +
                                std::to_string(buffer.added()) + " added, capacity " +
                                std::to_string(buffer.capacity()) +
                                "): its first transitions are gone");
  }
  if (transitions < 1 || transitions > buffer.size()) {
    throw std::invalid_argument("transitions: expected 1.." + std::to_string(buffer.size()) +
                                " (what the buffer holds), got " + std::to_string(transitions));
  }
  std::vector<hmd_sim::TrajectoryRecord> out;
  hmd_sim::TrajectoryRecord current;
  const auto fresh = [&] {
    current = {};
    current.scene = scene;
    current.id = out.size();
    current.obs_dim = buffer.obsDim();
    current.action_dim = buffer.actionDim();
    current.state_dim = buffer.stateDim();
    current.source = hmd_sim::TrajectorySource::kEpisode;
    current.seed = seed;
  };
  fresh();
  for (int64_t i = 0; i < transitions; ++i) {
    const float* obs = buffer.observationAt(i);
    current.observations.insert(current.observations.end(), obs, obs + buffer.obsDim());
    const float* action = buffer.actionAt(i);
    current.actions.insert(current.actions.end(), action, action + buffer.actionDim());
    const float* state = buffer.stateAt(i);
    current.states.insert(current.states.end(), state, state + buffer.stateDim());
    current.rewards.push_back(buffer.rewardAt(i));
    if (buffer.terminatedAt(i) || buffer.truncatedAt(i)) {
      current.terminated = buffer.terminatedAt(i);
      current.truncated = buffer.truncatedAt(i);
      out.push_back(std::move(current));
      fresh();
    }
  }
  if (current.length() > 0) out.push_back(std::move(current));
  return out;
}

}  // namespace hmd_planner
