#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hmd_sim/dataset_coverage.h"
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
  //! Sum of rewards over transitions: what a step of the data earns on average (locomotion: the
  //! quantity PTE's rounds are judged by; Maze2D: the share of steps at the goal).
  double mean_return_per_step = 0.0;
  LengthHistogram histogram;
  //! The scene's DatasetCoverage of the set (Maze2D: the share of ordered pairs of distinct free
  //! cells such that some trajectory visits the first and later the second, the start-goal pairs
  //! the data can teach a planner to connect); coverage_unit is empty for scenes without one.
  double coverage = 0.0;
  int64_t covered_pairs = 0;
  int64_t total_pairs = 0;
  std::string coverage_unit;
};

//! bin_width <= 0 picks a multiple of 10 that keeps the histogram within 20 bins.
//! `coverage` may be null (no coverage reported).
DatasetStats computeDatasetStats(const std::vector<TrajectoryRecord>& records,
                                 const DatasetCoverage* coverage, int bin_width = 0);

//! Human-readable report (counts, lengths, histogram bars, coverage where there is one).
std::string formatDatasetStats(const DatasetStats& stats);

}  // namespace hmd_sim
