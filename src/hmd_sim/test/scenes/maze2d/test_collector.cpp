#include <gtest/gtest.h>

#include <atomic>

#include "hmd_sim/scenes/maze2d/collector.h"
#include "hmd_sim/scenes/maze2d/maze2d_env.h"
#include "hmd_sim/scenes/maze2d/reference_scores.h"
#include "hmd_sim/worker_pool.h"

using hmd_sim::CollectConfig;
using hmd_sim::CollectKind;

namespace {

CollectConfig smallConfig(CollectKind kind, int threads) {
  CollectConfig config;
  config.scene = "maze2d-large";
  config.kind = kind;
  config.transitions = 20000;
  config.seed = 7;
  config.threads = threads;
  return config;
}

// Consecutive states of a trajectory are one physics step apart: never farther than the
// speed limit allows, never inside a wall.
void expectPhysical(const hmd_sim::TrajectoryRecord& record, const hmd_sim::MazeLayout& layout) {
  for (int t = 0; t < record.length(); ++t) {
    const float* s = record.observationAt(t);
    ASSERT_GT(layout.clearance({s[0], s[1]}),
              hmd_sim::Maze2dPhysics::kRadius - hmd_sim::Maze2dPhysics::kMaxContactPenetration);
    if (t == 0) continue;
    const float* p = record.observationAt(t - 1);
    ASSERT_LE(std::hypot(s[0] - p[0], s[1] - p[1]), 0.01 * 5.0 * std::sqrt(2.0) + 1e-5);
  }
}

}  // namespace

TEST(Collector, BaseTrajectoriesObeyTheExtendableRules) {
  const auto config = smallConfig(CollectKind::kBase, 2);
  const auto records = hmd_sim::collect(config);
  const hmd_sim::Maze2dEnv env(config.scene);
  const auto& layout = env.layout();
  int64_t total = 0;
  ASSERT_FALSE(records.empty());
  for (size_t i = 0; i < records.size(); ++i) {
    const auto& r = records[i];
    total += r.length();
    EXPECT_EQ(r.id, i);
    EXPECT_EQ(r.source, hmd_sim::TrajectorySource::kBase);
    EXPECT_GE(r.length(), 130);
    EXPECT_LE(r.length(), 160);
    const float* first = r.observationAt(0);
    const float* last = r.observationAt(r.length() - 1);
    const auto start_cell = hmd_sim::cellAt(first[0], first[1]);
    const auto goal_cell = hmd_sim::cellAt(r.goal[0], r.goal[1]);
    const int cells =
        layout.distancesFrom(start_cell)[static_cast<size_t>(layout.freeIndex(goal_cell))];
    EXPECT_GE(cells, 1);
    EXPECT_LE(cells, 5);
    EXPECT_LT(std::hypot(last[0] - r.goal[0], last[1] - r.goal[1]), 0.1);  // ends on arrival
    EXPECT_EQ(r.rewards.back(), 1.0F);
    for (float a : r.actions) EXPECT_LE(std::abs(a), 1.0F);
    expectPhysical(r, layout);
  }
  EXPECT_GE(total, config.transitions);
  EXPECT_LT(total, config.transitions + 160);
}

TEST(Collector, StandardStreamsAreCutAtGoalArrivals) {
  const auto config = smallConfig(CollectKind::kStandard, 2);
  const auto records = hmd_sim::collect(config);
  const hmd_sim::Maze2dEnv env(config.scene);
  int64_t total = 0;
  int arrivals = 0;
  for (size_t i = 0; i < records.size(); ++i) {
    const auto& r = records[i];
    total += r.length();
    EXPECT_EQ(r.source, hmd_sim::TrajectorySource::kStandard);
    const float* last = r.observationAt(r.length() - 1);
    const bool arrived = std::hypot(last[0] - r.goal[0], last[1] - r.goal[1]) < 0.1;
    arrivals += arrived ? 1 : 0;
    // No arrival inside a trajectory: only its last state may reach the goal it was driving to.
    for (int t = 0; t + 1 < r.length(); ++t) {
      const float* s = r.observationAt(t);
      ASSERT_GE(std::hypot(s[0] - r.goal[0], s[1] - r.goal[1]), 0.1) << "trajectory " << i;
    }
    expectPhysical(r, env.layout());
  }
  EXPECT_EQ(total, config.transitions);
  // Only each stream's last trajectory may end without an arrival.
  EXPECT_GE(arrivals, static_cast<int>(records.size()) - config.standard_streams);
  // Streams continue across goals: a trajectory starts where the previous one of its stream ended.
  int continuations = 0;
  for (size_t i = 1; i < records.size(); ++i) {
    const float* prev = records[i - 1].observationAt(records[i - 1].length() - 1);
    const float* next = records[i].observationAt(0);
    if (prev[0] == next[0] && prev[1] == next[1]) ++continuations;
  }
  EXPECT_GE(continuations, static_cast<int>(records.size()) - config.standard_streams);
}

TEST(Collector, SameSeedSameDataWhateverTheThreadCount) {
  for (auto kind : {CollectKind::kBase, CollectKind::kStandard}) {
    const auto one = hmd_sim::collect(smallConfig(kind, 1));
    const auto two = hmd_sim::collect(smallConfig(kind, 2));
    EXPECT_TRUE(one == two) << hmd_sim::toString(kind);
    auto other = smallConfig(kind, 2);
    other.seed = 8;
    EXPECT_FALSE(hmd_sim::collect(other) == one) << hmd_sim::toString(kind);
  }
}

TEST(Collector, RejectsBadConfigs) {
  auto config = smallConfig(CollectKind::kBase, 1);
  config.transitions = 0;
  EXPECT_THROW(hmd_sim::collect(config), std::invalid_argument);
  config = smallConfig(CollectKind::kBase, 1);
  config.scene = "maze2d-nowhere";
  EXPECT_THROW(hmd_sim::collect(config), std::invalid_argument);
  EXPECT_THROW(hmd_sim::parseCollectKind("long"), std::invalid_argument);
}

TEST(ReferenceScores, ExpertBeatsRandomTheSameWhateverTheThreadCount) {
  const hmd_sim::Maze2dSpec spec = hmd_sim::loadMaze2dSpec("maze2d-umaze");
  int reported = 0;
  const auto one = hmd_sim::estimateReferenceScores(spec, 6, 3, 1, [&](int done) {
    EXPECT_EQ(done, reported + 1);
    reported = done;
  });
  const auto two = hmd_sim::estimateReferenceScores(spec, 6, 3, 2);
  EXPECT_EQ(reported, 6);
  EXPECT_EQ(one.expert.mean, two.expert.mean);
  EXPECT_EQ(one.random.mean, two.random.mean);
  EXPECT_EQ(one.expert.episodes, 6);
  // The expert reaches the goal and stays; a random walk rarely gets there.
  EXPECT_GT(one.expert.mean, 100.0);
  EXPECT_LT(one.random.mean, one.expert.mean);
  EXPECT_GE(one.expert.stderr_, 0.0);
}

TEST(WorkerPool, AWorkersExceptionReachesTheCallerAfterEveryWorkerStopped) {
  std::atomic<int> finished{0};
  EXPECT_THROW(hmd_sim::runWorkers(2,
                                   [&](int w) {
                                     if (w == 1) throw hmd_sim::MujocoError("diverged");
                                     ++finished;
                                   }),
               hmd_sim::MujocoError);
  EXPECT_EQ(finished.load(), 1);
}
