#pragma once

#include <string>
#include <vector>

#include "hmd_pte/stitcher.h"
#include "hmd_sim/dataset_stats.h"

namespace hmd_pte {

//! What a round produced (round 0: the base set D0, no stitch counts).
struct RoundStats {
  int round = 0;
  hmd_sim::DatasetStats dataset;
  StitchCounts counts;
  //! Share of ordered free-cell pairs that some trajectory of rounds 1..r connects (round 0: D0's
  //! own coverage): what a planner trained on the union of the first r rounds, as the X planners
  //! are, sees connected. Negative when unknown (statistics written before it was recorded).
  double union_coverage = -1.0;
  //! Mean distance between the first bridge and the chosen target state k: the gap the refined
  //! bridge closes.
  double mean_gap() const {
    return counts.accepted > 0 ? counts.gap_sum / static_cast<double>(counts.accepted) : 0.0;
  }
};

//! Writes `path` atomically (temporary file, then rename).
void saveRoundStats(const RoundStats& stats, const std::string& path);
//! Throws hmd_planner::ModelError naming the file and field for a missing or malformed file.
RoundStats loadRoundStats(const std::string& path);
//! One line: round, count, mean and max length, coverage, gap, acceptance, rate.
std::string formatRoundStats(const RoundStats& stats);

}  // namespace hmd_pte
