#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "hmd_pte/bridge_check.h"
#include "hmd_pte/target_index.h"
#include "hmd_sim/scene_registry.h"

using hmd_pte::BridgeCheck;
using hmd_pte::BridgeVerdict;
using hmd_pte::TargetHit;
using hmd_pte::TargetIndex;
using hmd_sim::TrajectoryRecord;

namespace {

TrajectoryRecord randomWalk(std::mt19937_64& rng, uint64_t id, int length) {
  std::uniform_real_distribution<float> start(0.0F, 10.0F);
  std::normal_distribution<float> step(0.0F, 0.05F);
  TrajectoryRecord r;
  r.id = id;
  r.obs_dim = 4;
  r.action_dim = 2;
  float x = start(rng);
  float y = start(rng);
  for (int t = 0; t < length; ++t) {
    r.observations.insert(r.observations.end(), {x, y, 0.0F, 0.0F});
    r.actions.insert(r.actions.end(), {0.0F, 0.0F});
    r.rewards.push_back(0.0F);
    x += step(rng);
    y += step(rng);
  }
  return r;
}

}  // namespace

TEST(TargetIndex, FindsExactlyTheTargetsABruteForceScanFinds) {
  std::mt19937_64 rng(7);
  std::vector<TrajectoryRecord> targets;
  for (uint64_t i = 0; i < 400; ++i) targets.push_back(randomWalk(rng, i, 40));
  constexpr int kPrefix = 6;
  constexpr double kDelta = 0.4;
  const TargetIndex index(targets, kPrefix, kDelta, {0, 1});
  EXPECT_EQ(index.indexedStates(), 400 * (kPrefix + 1));
  for (int trial = 0; trial < 20; ++trial) {
    const TrajectoryRecord bridge = randomWalk(rng, 1000, 30);
    const auto hits = index.reachable(bridge.observations.data(), 30, 4, 5);
    std::map<int32_t, TargetHit> brute;
    for (size_t i = 0; i < targets.size(); ++i) {
      for (int k = 0; k <= kPrefix; ++k) {
        for (int j = 5; j < 30; ++j) {
          const float* a = targets[i].observationAt(k);
          const float* b = bridge.observationAt(j);
          const float d = std::hypot(a[0] - b[0], a[1] - b[1]);
          if (d > kDelta) continue;
          auto it = brute.find(static_cast<int32_t>(i));
          if (it == brute.end() || d < it->second.distance) {
            brute[static_cast<int32_t>(i)] = {static_cast<int32_t>(i), k, j, d};
          }
        }
      }
    }
    ASSERT_EQ(hits.size(), brute.size()) << "trial " << trial;
    for (const auto& hit : hits) {
      const TargetHit& expected = brute.at(hit.target);
      EXPECT_EQ(hit.k, expected.k);
      EXPECT_EQ(hit.bridge_index, expected.bridge_index);
      EXPECT_FLOAT_EQ(hit.distance, expected.distance);
    }
  }
}

TEST(TargetIndex, MeasuresEveryReachDimensionNotOnlyTheGridsTwo) {
  // Two targets at the same (x, y) but apart in column 2: only the near one is within delta
  // when all three reach dimensions count; both are when only x, y do.
  std::mt19937_64 rng(3);
  TrajectoryRecord near = randomWalk(rng, 0, 3);
  TrajectoryRecord far = near;
  far.id = 1;
  for (int t = 0; t < far.length(); ++t) far.observations[static_cast<size_t>(t) * 4 + 2] = 5.0F;
  const std::vector<TrajectoryRecord> targets{near, far};
  const std::vector<float> bridge(near.observations.begin(), near.observations.begin() + 4);
  const TargetIndex planar(targets, 2, 0.5, {0, 1});
  const TargetIndex spatial(targets, 2, 0.5, {0, 1, 2});
  EXPECT_EQ(planar.reachable(bridge.data(), 1, 4, 0).size(), 2U);
  const auto hits = spatial.reachable(bridge.data(), 1, 4, 0);
  ASSERT_EQ(hits.size(), 1U);
  EXPECT_EQ(hits[0].target, 0);
  EXPECT_EQ(hits[0].k, 0);
  EXPECT_FLOAT_EQ(hits[0].distance, 0.0F);
  // One reach dimension: the grid degenerates to a line.
  EXPECT_EQ(TargetIndex(targets, 2, 0.5, {2}).reachable(bridge.data(), 1, 4, 0).size(), 1U);
  EXPECT_THROW(spatial.reachable(bridge.data(), 1, 2, 0), std::invalid_argument);
}

TEST(TargetIndex, RejectsEmptyTargetsAndBadDelta) {
  EXPECT_THROW(TargetIndex({}, 5, 0.5, {0, 1}), std::invalid_argument);
  std::mt19937_64 rng(1);
  EXPECT_THROW(TargetIndex({randomWalk(rng, 0, 5)}, 5, 0.0, {0, 1}), std::invalid_argument);
  EXPECT_THROW(TargetIndex({randomWalk(rng, 0, 5)}, 5, 0.5, {}), std::invalid_argument);
  EXPECT_THROW(TargetIndex({randomWalk(rng, 0, 5)}, 5, 0.5, {0, 9}), std::invalid_argument);
}

TEST(BridgeCheck, RefusesWallsAndStepsLongerThanTheDynamicsAllow) {
  const auto scene = hmd_sim::makeSceneAdapter("maze2d-umaze");
  const BridgeCheck check(scene, 0.06);
  // Free row of umaze: cells (1, 1)..(1, 3).
  std::vector<float> ok;
  for (int t = 0; t <= 20; ++t) ok.insert(ok.end(), {1.0F, 1.0F + 0.05F * t, 0.0F, 0.0F});
  EXPECT_EQ(check.check(ok.data(), 4, 0, 21), BridgeVerdict::kValid);
  std::vector<float> jump = ok;
  jump[4 * 10 + 1] += 0.2F;
  EXPECT_EQ(check.check(jump.data(), 4, 0, 21), BridgeVerdict::kStep);
  std::vector<float> wall = ok;
  wall[size_t{4} * 20] = 0.0F;  // cell (0, 2) is the outer wall
  wall[size_t{4} * 19] = 0.05F;
  EXPECT_EQ(check.check(wall.data(), 4, 19, 21), BridgeVerdict::kWall);
  EXPECT_THROW(BridgeCheck(scene, 0.0), std::invalid_argument);
}
