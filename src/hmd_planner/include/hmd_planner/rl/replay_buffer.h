#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace hmd_planner {

//! One sampled minibatch, row-major float arrays of `size` rows.
struct TransitionBatch {
  int size = 0;
  std::vector<float> observations, actions, rewards, next_observations, terminals;
};

//! A fixed-capacity FIFO of transitions for off-policy learning. Besides what SAC samples it keeps
//! each transition's full simulator state and whether its episode ended there (terminated or
//! truncated), so that a prefix of the buffer can be written out as whole episodes (D4RL's
//! medium-replay).
class ReplayBuffer {
 public:
  ReplayBuffer(int64_t capacity, int obs_dim, int action_dim, int state_dim);

  void add(const float* observation, const float* action, float reward,
           const float* next_observation, const float* state, bool terminated, bool truncated);
  //! `batch` transitions drawn uniformly with replacement from what the buffer holds.
  TransitionBatch sample(int batch, std::mt19937_64& rng) const;

  int64_t size() const { return size_; }
  int64_t capacity() const { return capacity_; }
  int64_t added() const { return added_; }  //!< transitions ever added (size() until full)
  int obsDim() const { return obs_dim_; }
  int actionDim() const { return action_dim_; }
  int stateDim() const { return state_dim_; }

  //! Row `i` (0 = oldest held) of each field.
  const float* observationAt(int64_t i) const { return row(observations_, i, obs_dim_); }
  const float* actionAt(int64_t i) const { return row(actions_, i, action_dim_); }
  const float* stateAt(int64_t i) const { return row(states_, i, state_dim_); }
  float rewardAt(int64_t i) const { return rewards_[slot(i)]; }
  bool terminatedAt(int64_t i) const { return flags_[slot(i)] == 1; }
  bool truncatedAt(int64_t i) const { return flags_[slot(i)] == 2; }

  //! Writes / reads the whole buffer as one binary file (atomically: a temporary name, then a
  //! rename). load() throws std::runtime_error naming the file when it is missing, truncated or
  //! of other dimensions.
  void save(const std::string& path) const;
  void load(const std::string& path);

 private:
  size_t slot(int64_t i) const {
    return static_cast<size_t>((size_ < capacity_ ? i : (next_ + i) % capacity_));
  }
  const float* row(const std::vector<float>& data, int64_t i, int width) const {
    return data.data() + slot(i) * static_cast<size_t>(width);
  }

  int64_t capacity_;
  int obs_dim_, action_dim_, state_dim_;
  int64_t size_ = 0;
  int64_t next_ = 0;
  int64_t added_ = 0;
  std::vector<float> observations_, actions_, rewards_, next_observations_, states_;
  std::vector<uint8_t> flags_;  //!< 0 running, 1 terminated, 2 truncated
};

}  // namespace hmd_planner
