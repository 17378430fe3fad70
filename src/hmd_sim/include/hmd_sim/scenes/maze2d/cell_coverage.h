#pragma once

#include <vector>

#include "hmd_sim/dataset_coverage.h"
#include "hmd_sim/scenes/maze2d/maze_layout.h"
#include "hmd_sim/trajectory_record.h"

namespace hmd_sim {

//! covered[a * n + b] for free-cell indices a, b (n = layout.freeCells().size()): some trajectory
//! visits cell a and later enters cell b for the first time.
std::vector<bool> coveredCellPairs(const std::vector<TrajectoryRecord>& records,
                                   const MazeLayout& layout);

//! Maze2D's coverage: the ordered pairs of distinct free cells that some trajectory connects,
//! each counted once however many sets connect it.
class CellPairCoverage : public DatasetCoverage {
 public:
  explicit CellPairCoverage(MazeLayout layout);
  Count of(const std::vector<TrajectoryRecord>& records) const override;
  double add(const std::vector<TrajectoryRecord>& records) override;
  std::string unit() const override { return "ordered cell pairs"; }

 private:
  int64_t totalPairs() const;

  MazeLayout layout_;
  std::vector<bool> covered_;
  int64_t covered_count_ = 0;
};

}  // namespace hmd_sim
