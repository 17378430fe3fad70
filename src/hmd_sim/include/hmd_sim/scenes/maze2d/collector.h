#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hmd_sim/trajectory_record.h"

namespace hmd_sim {

enum class CollectKind {
  kBase,      //!< independent short trajectories (the paper's extendable D0)
  kStandard,  //!< D4RL-style continuous streams cut at goal arrivals (what Diffuser and HD use)
};

//! Parses "base" / "standard"; throws std::invalid_argument otherwise.
CollectKind parseCollectKind(const std::string& text);
std::string toString(CollectKind kind);

struct CollectConfig {
  std::string scene = "maze2d-large";
  CollectKind kind = CollectKind::kBase;
  int64_t transitions = 1000000;  //!< stop once at least this many steps are collected
  uint64_t seed = 0;
  int threads = 2;
  // kBase: start and goal at most this many cells apart (shortest path), kept when the expert
  // arrives within [min_length, max_length] steps.
  int base_max_cells = 5;
  int base_min_length = 130;
  int base_max_length = 160;
  //! Gaussian action noise (D4RL's --noisy uses 0.5), added before clipping.
  double action_noise = 0.0;
  //! kStandard: number of independent continuous streams the budget is split over. Fixed, so
  //! the data do not depend on the thread count.
  int standard_streams = 8;
};

using CollectProgress = std::function<void(int64_t transitions_done)>;

//! Runs the expert and returns the trajectories in a deterministic order (same config -> same
//! data, whatever the thread count). Rewards are sparse against each trajectory's own goal.
std::vector<TrajectoryRecord> collect(const CollectConfig& config,
                                      const CollectProgress& progress = {});

}  // namespace hmd_sim
