#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hmd_sim/normalized_score.h"
#include "hmd_sim/trajectory_record.h"

namespace hmd_sim {

//! Statistics of a return-maximising dataset (locomotion): lengths, returns, normalised returns
//! and, for segments, the return per step that PTE is judged by.
struct ReturnStats {
  std::string scene;
  int64_t trajectories = 0;
  int64_t steps = 0;
  int64_t terminated = 0;
  int64_t truncated = 0;
  bool segments = false;  //!< every trajectory is a kSegment piece of an episode
  double mean_length = 0.0;
  double mean_return = 0.0;
  double mean_normalized = 0.0;  //!< the mean of each trajectory's normalised return (episodes)
  std::vector<double> lengths, returns, normalized, return_per_step;
};

ReturnStats computeReturnStats(const std::vector<TrajectoryRecord>& records,
                               const ReferenceScores& reference);

//! Summary lines and text histograms (10 bins) of lengths, returns and normalised returns (or,
//! for segments, return per step).
std::string formatReturnStats(const ReturnStats& stats);

//! Histograms of the same quantities side by side, with the title on top; throws
//! std::runtime_error naming the path when it cannot be written.
void plotReturnStats(const ReturnStats& stats, const std::string& title, const std::string& path);

}  // namespace hmd_sim
