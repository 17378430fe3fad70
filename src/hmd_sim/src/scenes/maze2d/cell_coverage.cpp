#include "hmd_sim/scenes/maze2d/cell_coverage.h"

#include <algorithm>
#include <utility>

namespace hmd_sim {

std::vector<bool> coveredCellPairs(const std::vector<TrajectoryRecord>& records,
                                   const MazeLayout& layout) {
  const size_t cells = layout.freeCells().size();
  // Each trajectory marks (a, b) for every cell a it visits and every cell b first entered after.
  std::vector<bool> covered(cells * cells, false);
  std::vector<int> order;
  std::vector<bool> seen(cells);
  for (const auto& record : records) {
    order.clear();
    std::fill(seen.begin(), seen.end(), false);
    for (int t = 0; t < record.length(); ++t) {
      const float* s = record.observationAt(t);
      const int index = layout.freeIndex(cellAt(s[0], s[1]));
      if (index < 0 || seen[static_cast<size_t>(index)]) continue;
      seen[static_cast<size_t>(index)] = true;
      order.push_back(index);
    }
    for (size_t i = 0; i < order.size(); ++i) {
      for (size_t j = i + 1; j < order.size(); ++j) {
        covered[static_cast<size_t>(order[i]) * cells + static_cast<size_t>(order[j])] = true;
      }
    }
  }
  return covered;
}

CellPairCoverage::CellPairCoverage(MazeLayout layout)
    : layout_(std::move(layout)),
      covered_(layout_.freeCells().size() * layout_.freeCells().size(), false) {}

int64_t CellPairCoverage::totalPairs() const {
  const auto cells = static_cast<int64_t>(layout_.freeCells().size());
  return cells * (cells - 1);
}

DatasetCoverage::Count CellPairCoverage::of(const std::vector<TrajectoryRecord>& records) const {
  const std::vector<bool> covered = coveredCellPairs(records, layout_);
  return {std::count(covered.begin(), covered.end(), true), totalPairs()};
}

double CellPairCoverage::add(const std::vector<TrajectoryRecord>& records) {
  const std::vector<bool> covered = coveredCellPairs(records, layout_);
  for (size_t i = 0; i < covered.size(); ++i) {
    if (covered[i] && !covered_[i]) {
      covered_[i] = true;
      ++covered_count_;
    }
  }
  return Count{covered_count_, totalPairs()}.share();
}

}  // namespace hmd_sim
