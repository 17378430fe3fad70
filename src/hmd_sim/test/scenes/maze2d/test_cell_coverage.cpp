#include <gtest/gtest.h>

#include "hmd_sim/dataset_stats.h"
#include "hmd_sim/scenes/maze2d/cell_coverage.h"

namespace {

hmd_sim::TrajectoryRecord pathThrough(const std::vector<std::pair<float, float>>& xy) {
  hmd_sim::TrajectoryRecord r;
  r.scene = "test";
  r.obs_dim = 4;
  r.action_dim = 2;
  for (const auto& [x, y] : xy) {
    r.observations.insert(r.observations.end(), {x, y, 0.0F, 0.0F});
    r.actions.insert(r.actions.end(), {0.0F, 0.0F});
    r.rewards.push_back(0.0F);
  }
  return r;
}

}  // namespace

TEST(DatasetStats, CountsLengthsAndOrderedCoverage) {
  // A corridor of four free cells (1,1) .. (1,4).
  const auto layout = hmd_sim::MazeLayout::fromRows({"######", "#GOOO#", "######"});
  const auto forward = pathThrough({{1, 1}, {1, 1.4F}, {1, 2}, {1, 3}});  // (1,1)->(1,2)->(1,3)
  const auto back = pathThrough({{1, 4}, {1, 3}});                        // (1,4)->(1,3)
  const hmd_sim::CellPairCoverage coverage(layout);
  const auto stats = hmd_sim::computeDatasetStats({forward, back}, &coverage, 2);
  EXPECT_EQ(stats.trajectories, 2);
  EXPECT_EQ(stats.transitions, 6);
  EXPECT_EQ(stats.min_length, 2);
  EXPECT_EQ(stats.max_length, 4);
  EXPECT_DOUBLE_EQ(stats.mean_length, 3.0);
  EXPECT_EQ(stats.total_pairs, 12);
  EXPECT_EQ(stats.covered_pairs, 4);  // (1,1)->(1,2), (1,1)->(1,3), (1,2)->(1,3), (1,4)->(1,3)
  EXPECT_DOUBLE_EQ(stats.coverage, 4.0 / 12.0);
  ASSERT_EQ(stats.histogram.counts.size(), 2U);
  EXPECT_EQ(stats.histogram.counts[0], 1);
  EXPECT_EQ(stats.histogram.counts[1], 1);
  EXPECT_NE(hmd_sim::formatDatasetStats(stats).find("33.33% (4 of 12 ordered cell pairs)"),
            std::string::npos);
  // Without a coverage the report has the lengths and no coverage line.
  const auto plain = hmd_sim::computeDatasetStats({forward, back}, nullptr, 2);
  EXPECT_EQ(plain.transitions, 6);
  EXPECT_TRUE(plain.coverage_unit.empty());
  EXPECT_EQ(hmd_sim::formatDatasetStats(plain).find("coverage"), std::string::npos);
}

TEST(CellPairCoverage, UnionCountsEachPairOnce) {
  const auto layout = hmd_sim::MazeLayout::fromRows({"######", "#GOOO#", "######"});
  hmd_sim::CellPairCoverage covered(layout);
  const auto forward = pathThrough({{1, 1}, {1, 2}, {1, 3}});  // 3 pairs
  const auto overlap = pathThrough({{1, 2}, {1, 3}, {1, 4}});  // (1,2)->(1,3) again, 2 new
  EXPECT_DOUBLE_EQ(covered.add({forward}), 3.0 / 12.0);
  EXPECT_DOUBLE_EQ(covered.add({overlap}), 5.0 / 12.0);
  EXPECT_DOUBLE_EQ(covered.add({}), 5.0 / 12.0);
}
