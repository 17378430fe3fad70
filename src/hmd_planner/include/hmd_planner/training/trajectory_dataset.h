#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "hmd_planner/diffusion/normalizer.h"
#include "hmd_sim/trajectory_record.h"

namespace hmd_planner {

//! All trajectories of one or more dataset bags in one contiguous, normalised float buffer.
//! Each row is [actions (Da), observations (Do), reward (1)]; actions and observations are
//! normalised with the dataset's normaliser, rewards are kept as they are.
class TrajectoryDataset {
 public:
  //! Throws std::invalid_argument for an empty set or trajectories of different dims or scenes.
  TrajectoryDataset(const std::vector<hmd_sim::TrajectoryRecord>& records,
                    Normalizer::Kind normalizer_kind);
  //! Uses a given normaliser (a trained model's) instead of fitting one.
  TrajectoryDataset(const std::vector<hmd_sim::TrajectoryRecord>& records, Normalizer normalizer);
  //! Reads every bag (hmd_sim::readDatasetBag) and concatenates them.
  static std::vector<hmd_sim::TrajectoryRecord> readBags(const std::vector<std::string>& bags);

  const std::string& scene() const { return scene_; }
  int obsDim() const { return obs_dim_; }
  int actionDim() const { return action_dim_; }
  int rowWidth() const { return action_dim_ + obs_dim_ + 1; }
  int64_t trajectories() const { return static_cast<int64_t>(lengths_.size()); }
  int64_t transitions() const { return static_cast<int64_t>(rows_.size()) / rowWidth(); }
  int length(int64_t trajectory) const { return lengths_[static_cast<size_t>(trajectory)]; }
  //! Whether the task ended the trajectory (a fall), not the time limit or a cut.
  bool terminated(int64_t trajectory) const {
    return terminated_[static_cast<size_t>(trajectory)] != 0;
  }
  int maxLength() const;
  //! Normaliser over the [actions, observations] columns.
  const Normalizer& normalizer() const { return normalizer_; }
  //! Row t of a trajectory.
  const float* row(int64_t trajectory, int t) const {
    return rows_.data() + (offsets_[static_cast<size_t>(trajectory)] + t) * rowWidth();
  }

 private:
  void load(const std::vector<hmd_sim::TrajectoryRecord>& records);

  std::string scene_;
  int obs_dim_ = 0;
  int action_dim_ = 0;
  Normalizer normalizer_;
  std::vector<float> rows_;
  std::vector<int64_t> offsets_;
  std::vector<int> lengths_;
  std::vector<char> terminated_;
};

//! What a window holds.
struct WindowSpec {
  int horizon = 32;             //!< states per window
  int stride = 1;               //!< environment steps between consecutive window states
  bool include_actions = true;  //!< [actions, obs] columns, or observations only
  //! States a window may run past its trajectory's last row, each a copy of that row: a level
  //! whose windows are longer than most trajectories then also learns from the trajectories that
  //! end (arrive) inside the window, as "arrive, then stay".
  int pad_end = 0;
  int64_t span() const { return static_cast<int64_t>(horizon - 1) * stride + 1; }
  //! Steps of a trajectory a window must cover: span() less the padded states.
  int64_t coveredSpan() const { return static_cast<int64_t>(horizon - 1 - pad_end) * stride + 1; }
  int channels(int action_dim, int obs_dim) const {
    return include_actions ? action_dim + obs_dim : obs_dim;
  }
  //! Empty when the fields are consistent, else what is wrong ("field 'pad_end' must be ..."):
  //! the recipe reader and the sampler both refuse with it, so the rules live in one place.
  std::string validationError() const;
};

//! Draws windows uniformly over every valid (trajectory, offset) pair: `horizon` rows taken
//! `stride` apart, starting at a random offset (rows past the trajectory's end, up to `pad_end`
//! of them, repeat its last row). Serves every planner: Diffuser (stride 1), HD's jumpy level
//! (stride 15) and each HM-Diffuser level.
class WindowSampler {
 public:
  WindowSampler(const TrajectoryDataset& dataset, WindowSpec spec, uint64_t seed);

  const WindowSpec& spec() const { return spec_; }
  int64_t validWindows() const { return cumulative_.empty() ? 0 : cumulative_.back(); }
  //! Trajectories long enough to hold at least one window: a level whose windows come from a
  //! handful of them learns those few paths, however many windows they hold.
  int64_t trajectoriesHoldingWindows() const { return holding_; }
  //! Trajectories in the data this sampler draws from, long enough or not.
  int64_t trajectories() const { return dataset_.trajectories(); }

  //! [batch, horizon, channels] of normalised values.
  torch::Tensor sample(int64_t batch);
  //! Same, and the full rows ([batch, horizon, rowWidth]) for heads that need rewards.
  torch::Tensor sampleRows(int64_t batch);
  //! sample(batch), and where each window starts (trajectory, first row) for targets that
  //! depend on the rest of its trajectory (the value head's return-to-go).
  torch::Tensor sample(int64_t batch, std::vector<std::pair<int64_t, int>>* origins);

  std::string rngState() const;
  void setRngState(const std::string& state);

 private:
  void pick(int64_t* trajectory, int* start);
  //! `width` columns from `first_column` of every row of `batch` random windows.
  torch::Tensor gather(int64_t batch, int first_column, int width,
                       std::vector<std::pair<int64_t, int>>* origins = nullptr);

  const TrajectoryDataset& dataset_;
  WindowSpec spec_;
  std::vector<int64_t> cumulative_;  // windows in trajectories [0, i]
  int64_t holding_ = 0;
  std::mt19937_64 rng_;
};

}  // namespace hmd_planner
