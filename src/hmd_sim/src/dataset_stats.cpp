#include "hmd_sim/dataset_stats.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <sstream>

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

CoverageUnion::CoverageUnion(const MazeLayout& layout)
    : layout_(layout), covered_(layout.freeCells().size() * layout.freeCells().size(), false) {}

double CoverageUnion::add(const std::vector<TrajectoryRecord>& records) {
  const std::vector<bool> covered = coveredCellPairs(records, layout_);
  for (size_t i = 0; i < covered.size(); ++i) {
    if (covered[i] && !covered_[i]) {
      covered_[i] = true;
      ++covered_count_;
    }
  }
  const size_t cells = layout_.freeCells().size();
  const auto total = static_cast<int64_t>(cells * (cells - 1));
  return total > 0 ? static_cast<double>(covered_count_) / static_cast<double>(total) : 0.0;
}

DatasetStats computeDatasetStats(const std::vector<TrajectoryRecord>& records,
                                 const MazeLayout& layout, int bin_width) {
  DatasetStats stats;
  stats.trajectories = static_cast<int64_t>(records.size());
  const size_t cells = layout.freeCells().size();
  stats.total_pairs = static_cast<int64_t>(cells * (cells - 1));
  if (records.empty()) return stats;
  stats.min_length = std::numeric_limits<int>::max();
  for (const auto& record : records) {
    stats.transitions += record.length();
    stats.min_length = std::min(stats.min_length, record.length());
    stats.max_length = std::max(stats.max_length, record.length());
  }
  stats.mean_length = static_cast<double>(stats.transitions) / static_cast<double>(records.size());

  LengthHistogram& hist = stats.histogram;
  if (bin_width <= 0) {
    const int span = stats.max_length - stats.min_length + 1;
    bin_width = std::max(10, (span + 199) / 200 * 10);
  }
  hist.bin_width = bin_width;
  hist.first_bin = stats.min_length / bin_width * bin_width;
  hist.counts.assign(static_cast<size_t>((stats.max_length - hist.first_bin) / bin_width) + 1, 0);
  for (const auto& record : records) {
    ++hist.counts[static_cast<size_t>((record.length() - hist.first_bin) / bin_width)];
  }

  const std::vector<bool> covered = coveredCellPairs(records, layout);
  stats.covered_pairs = std::count(covered.begin(), covered.end(), true);
  stats.coverage = stats.total_pairs > 0 ? static_cast<double>(stats.covered_pairs) /
                                               static_cast<double>(stats.total_pairs)
                                         : 0.0;
  return stats;
}

std::string formatDatasetStats(const DatasetStats& stats) {
  std::ostringstream out;
  char line[160];
  std::snprintf(line, sizeof(line),
                "trajectories: %lld\ntransitions: %lld\nlength: min %d, mean %.1f, max %d\n",
                static_cast<long long>(stats.trajectories),
                static_cast<long long>(stats.transitions), stats.min_length, stats.mean_length,
                stats.max_length);
  out << line << "length histogram:\n";
  const int64_t peak = stats.histogram.counts.empty()
                           ? 1
                           : std::max<int64_t>(1, *std::max_element(stats.histogram.counts.begin(),
                                                                    stats.histogram.counts.end()));
  for (size_t i = 0; i < stats.histogram.counts.size(); ++i) {
    const int lo = stats.histogram.first_bin + static_cast<int>(i) * stats.histogram.bin_width;
    const int64_t count = stats.histogram.counts[i];
    std::snprintf(line, sizeof(line), "  %5d-%-5d %8lld %s\n", lo,
                  lo + stats.histogram.bin_width - 1, static_cast<long long>(count),
                  std::string(static_cast<size_t>(40 * count / peak), '#').c_str());
    out << line;
  }
  std::snprintf(line, sizeof(line),
                "start-goal coverage: %.2f%% (%lld of %lld ordered cell pairs)\n",
                100.0 * stats.coverage, static_cast<long long>(stats.covered_pairs),
                static_cast<long long>(stats.total_pairs));
  out << line;
  return out.str();
}

}  // namespace hmd_sim
