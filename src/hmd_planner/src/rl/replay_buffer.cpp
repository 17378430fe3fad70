#include "hmd_planner/rl/replay_buffer.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace hmd_planner {
namespace {

constexpr uint64_t kMagic = 0x31465542534D4448ULL;  // "HDMSBUF1"

template <typename T>
void writeVector(std::ofstream& out, const std::vector<T>& values) {
  out.write(reinterpret_cast<const char*>(values.data()),
            static_cast<std::streamsize>(values.size() * sizeof(T)));
}

template <typename T>
void readVector(std::ifstream& in, std::vector<T>& values) {
  in.read(reinterpret_cast<char*>(values.data()),
          static_cast<std::streamsize>(values.size() * sizeof(T)));
}

}  // namespace

ReplayBuffer::ReplayBuffer(int64_t capacity, int obs_dim, int action_dim, int state_dim)
    : capacity_(capacity), obs_dim_(obs_dim), action_dim_(action_dim), state_dim_(state_dim) {
  if (capacity <= 0 || obs_dim <= 0 || action_dim <= 0 || state_dim < 0) {
    throw std::invalid_argument("ReplayBuffer: capacity, obs_dim and action_dim must be positive");
  }
  const auto n = static_cast<size_t>(capacity);
  observations_.resize(n * static_cast<size_t>(obs_dim));
  next_observations_.resize(n * static_cast<size_t>(obs_dim));
  actions_.resize(n * static_cast<size_t>(action_dim));
  states_.resize(n * static_cast<size_t>(state_dim));
  rewards_.resize(n);
  flags_.resize(n);
}

void ReplayBuffer::add(const float* observation, const float* action, float reward,
                       const float* next_observation, const float* state, bool terminated,
                       bool truncated) {
  const auto at = static_cast<size_t>(next_);
  std::copy_n(observation, obs_dim_, observations_.begin() + at * obs_dim_);
  std::copy_n(next_observation, obs_dim_, next_observations_.begin() + at * obs_dim_);
  std::copy_n(action, action_dim_, actions_.begin() + at * action_dim_);
  if (state_dim_ > 0) std::copy_n(state, state_dim_, states_.begin() + at * state_dim_);
  rewards_[at] = reward;
  flags_[at] = terminated ? 1 : (truncated ? 2 : 0);
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
  ++added_;
}

TransitionBatch ReplayBuffer::sample(int batch, std::mt19937_64& rng) const {
  if (size_ == 0) throw std::logic_error("ReplayBuffer::sample: the buffer is empty");
  TransitionBatch out;
  out.size = batch;
  const auto b = static_cast<size_t>(batch);
  out.observations.resize(b * obs_dim_);
  out.next_observations.resize(b * obs_dim_);
  out.actions.resize(b * action_dim_);
  out.rewards.resize(b);
  out.terminals.resize(b);
  std::uniform_int_distribution<int64_t> pick(0, size_ - 1);
  for (size_t k = 0; k < b; ++k) {
    const auto i = static_cast<size_t>(pick(rng));
    std::copy_n(observations_.begin() + i * obs_dim_, obs_dim_,
                out.observations.begin() + k * obs_dim_);
    std::copy_n(next_observations_.begin() + i * obs_dim_, obs_dim_,
                out.next_observations.begin() + k * obs_dim_);
    std::copy_n(actions_.begin() + i * action_dim_, action_dim_,
                out.actions.begin() + k * action_dim_);
    out.rewards[k] = rewards_[i];
    // Only a real termination stops the bootstrap: a time-limit cut does not end the task.
    out.terminals[k] = flags_[i] == 1 ? 1.0F : 0.0F;
  }
  return out;
}

void ReplayBuffer::save(const std::string& path) const {
  const std::string tmp = path + "." + std::to_string(::getpid()) + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot write the replay buffer");
    const int64_t header[] = {static_cast<int64_t>(kMagic),
                              capacity_,
                              obs_dim_,
                              action_dim_,
                              state_dim_,
                              size_,
                              next_,
                              added_};
    out.write(reinterpret_cast<const char*>(header), sizeof(header));
    writeVector(out, observations_);
    writeVector(out, next_observations_);
    writeVector(out, actions_);
    writeVector(out, states_);
    writeVector(out, rewards_);
    writeVector(out, flags_);
    if (!out) throw std::runtime_error(path + ": writing the replay buffer failed (disk full?)");
  }
  std::filesystem::rename(tmp, path);
}

void ReplayBuffer::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": no replay buffer file");
  int64_t header[8] = {};
  in.read(reinterpret_cast<char*>(header), sizeof(header));
  if (!in || header[0] != static_cast<int64_t>(kMagic)) {
    throw std::runtime_error(path + ": not a replay buffer file");
  }
  if (header[1] != capacity_ || header[2] != obs_dim_ || header[3] != action_dim_ ||
      header[4] != state_dim_) {
    throw std::runtime_error(path + ": replay buffer of capacity " + std::to_string(header[1]) +
                             " and dims " + std::to_string(header[2]) + "/" +
                             std::to_string(header[3]) + "/" + std::to_string(header[4]) +
                             ", expected " + std::to_string(capacity_) + " and " +
                             std::to_string(obs_dim_) + "/" + std::to_string(action_dim_) + "/" +
                             std::to_string(state_dim_));
  }
  size_ = header[5];
  next_ = header[6];
  added_ = header[7];
  readVector(in, observations_);
  readVector(in, next_observations_);
  readVector(in, actions_);
  readVector(in, states_);
  readVector(in, rewards_);
  readVector(in, flags_);
  if (!in) throw std::runtime_error(path + ": truncated replay buffer file");
}

}  // namespace hmd_planner
