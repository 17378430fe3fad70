#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hmd_sim/maze_layout.h"
#include "hmd_sim/trajectory_record.h"

namespace hmd_sim {

struct LengthHistogram {
  int bin_width = 10;
  int first_bin = 0;            //!< lower edge of bin 0
  std::vector<int64_t> counts;  //!< counts[i]: lengths in [first_bin + i*w, first_bin + (i+1)*w)
};

struct DatasetStats {
  int64_t trajectories = 0;
  int64_t transitions = 0;  //!< sum of trajectory lengths
  int min_length = 0;
  int max_length = 0;
  double mean_length = 0.0;
  LengthHistogram histogram;
  //! Share of ordered pairs (a, b) of distinct free cells such that some trajectory visits a and
  //! later b: the start-goal pairs the data can teach a planner to connect.
  double coverage = 0.0;
  int64_t covered_pairs = 0;
  int64_t total_pairs = 0;
};

//! covered[a * n + b] for free-cell indices a, b (n = layout.freeCells().size()): some trajectory
//! visits cell a and later enters cell b for the first time.
std::vector<bool> coveredCellPairs(const std::vector<TrajectoryRecord>& records,
                                   const MazeLayout& layout);

//! The ordered free-cell pairs that several sets of trajectories connect together, e.g. the union
//! of PTE rounds a planner trains on. Keeps a reference to `layout`.
class CoverageUnion {
 public:
  explicit CoverageUnion(const MazeLayout& layout);
  //! Adds the pairs `records` connect; returns the share of all ordered pairs connected so far.
  double add(const std::vector<TrajectoryRecord>& records);

 private:
  const MazeLayout& layout_;
  std::vector<bool> covered_;
  int64_t covered_count_ = 0;
};

//! bin_width <= 0 picks a multiple of 10 that keeps the histogram within 20 bins.
DatasetStats computeDatasetStats(const std::vector<TrajectoryRecord>& records,
                                 const MazeLayout& layout, int bin_width = 0);

//! Human-readable report (counts, lengths, histogram bars, coverage).
std::string formatDatasetStats(const DatasetStats& stats);

}  // namespace hmd_sim
