#include "hmd_sim/dataset_stats.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <sstream>

namespace hmd_sim {

DatasetStats computeDatasetStats(const std::vector<TrajectoryRecord>& records,
                                 const DatasetCoverage* coverage, int bin_width) {
  DatasetStats stats;
  stats.trajectories = static_cast<int64_t>(records.size());
  if (coverage != nullptr) {
    const DatasetCoverage::Count count = coverage->of(records);
    stats.covered_pairs = count.covered;
    stats.total_pairs = count.total;
    stats.coverage = count.share();
    stats.coverage_unit = coverage->unit();
  }
  if (records.empty()) return stats;
  stats.min_length = std::numeric_limits<int>::max();
  double reward_sum = 0.0;
  for (const auto& record : records) {
    for (const float r : record.rewards) reward_sum += r;
    stats.transitions += record.length();
    stats.min_length = std::min(stats.min_length, record.length());
    stats.max_length = std::max(stats.max_length, record.length());
  }
  stats.mean_length = static_cast<double>(stats.transitions) / static_cast<double>(records.size());
  if (stats.transitions > 0) {
    stats.mean_return_per_step = reward_sum / static_cast<double>(stats.transitions);
  }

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
  if (!stats.coverage_unit.empty()) {
    std::snprintf(line, sizeof(line), "start-goal coverage: %.2f%% (%lld of %lld %s)\n",
                  100.0 * stats.coverage, static_cast<long long>(stats.covered_pairs),
                  static_cast<long long>(stats.total_pairs), stats.coverage_unit.c_str());
    out << line;
  }
  return out.str();
}

}  // namespace hmd_sim
