#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "hmd_pte/bridge_check.h"
#include "hmd_pte/kd_tree.h"
#include "hmd_pte/target_index.h"
#include "hmd_sim/env.h"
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

// Locomotion's reachability: all 11 dimensions of a Hopper-sized observation, each scaled by
// 1 / its spread (velocities spread 20x wider than angles here), answered by the k-d tree.
TEST(TargetIndex, FullStateIndexFindsWhatABruteForceScanFindsUnderPerDimensionScales) {
  constexpr int kDim = 11;
  std::mt19937_64 rng(5);
  std::normal_distribution<float> unit(0.0F, 1.0F);
  std::vector<float> spread(kDim);
  for (int d = 0; d < kDim; ++d) spread[static_cast<size_t>(d)] = d < 5 ? 0.5F : 10.0F;
  auto walk = [&](uint64_t id, int length) {
    TrajectoryRecord r;
    r.id = id;
    r.obs_dim = kDim;
    r.action_dim = 3;
    std::vector<float> x(kDim);
    for (int d = 0; d < kDim; ++d) {
      x[static_cast<size_t>(d)] = spread[static_cast<size_t>(d)] * unit(rng);
    }
    for (int t = 0; t < length; ++t) {
      r.observations.insert(r.observations.end(), x.begin(), x.end());
      r.actions.insert(r.actions.end(), {0.0F, 0.0F, 0.0F});
      r.rewards.push_back(0.0F);
      for (int d = 0; d < kDim; ++d) {
        x[static_cast<size_t>(d)] += 0.3F * spread[static_cast<size_t>(d)] * unit(rng);
      }
    }
    return r;
  };
  std::vector<TrajectoryRecord> targets;
  for (uint64_t i = 0; i < 3000; ++i) targets.push_back(walk(i, 10));
  std::vector<int> dims(kDim);
  std::vector<double> scale(kDim);
  for (int d = 0; d < kDim; ++d) {
    dims[static_cast<size_t>(d)] = d;
    scale[static_cast<size_t>(d)] = 1.0 / spread[static_cast<size_t>(d)];
  }
  constexpr int kPrefix = 2;
  constexpr double kDelta = 2.5;
  const TargetIndex index(targets, kPrefix, kDelta, dims, scale);
  EXPECT_EQ(index.indexedStates(), 3000 * (kPrefix + 1));
  size_t total_hits = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const TrajectoryRecord bridge = walk(100000, 8);
    const auto hits = index.reachable(bridge.observations.data(), 8, kDim, 3);
    std::map<int32_t, TargetHit> brute;
    for (size_t i = 0; i < targets.size(); ++i) {
      for (int k = 0; k <= kPrefix; ++k) {
        for (int j = 3; j < 8; ++j) {
          const float* a = targets[i].observationAt(k);
          const float* b = bridge.observationAt(j);
          float squared = 0.0F;
          for (int d = 0; d < kDim; ++d) {
            const float s = static_cast<float>(scale[static_cast<size_t>(d)]);
            squared += (a[d] * s - b[d] * s) * (a[d] * s - b[d] * s);
          }
          const float dist = std::sqrt(squared);
          if (dist > kDelta) continue;
          auto it = brute.find(static_cast<int32_t>(i));
          if (it == brute.end() || dist < it->second.distance) {
            brute[static_cast<int32_t>(i)] = {static_cast<int32_t>(i), k, j, dist};
          }
        }
      }
    }
    ASSERT_EQ(hits.size(), brute.size()) << "trial " << trial;
    total_hits += hits.size();
    for (const auto& hit : hits) {
      const TargetHit& expected = brute.at(hit.target);
      EXPECT_EQ(hit.k, expected.k);
      EXPECT_EQ(hit.bridge_index, expected.bridge_index);
      EXPECT_NEAR(hit.distance, expected.distance, 1e-5);
    }
  }
  EXPECT_GT(total_hits, 10U) << "the check needs hits to compare";
  EXPECT_THROW(TargetIndex(targets, kPrefix, kDelta, dims, {1.0}), std::invalid_argument);
  scale[3] = 0.0;
  EXPECT_THROW(TargetIndex(targets, kPrefix, kDelta, dims, scale), std::invalid_argument);
}

TEST(KdTree, RadiusQueriesMatchABruteForceScanWithDuplicatesAndEmptyTrees) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<float> uniform(-1.0F, 1.0F);
  std::vector<float> points;
  for (int i = 0; i < 2000; ++i) {
    for (int d = 0; d < 5; ++d) points.push_back(i % 7 == 0 ? 0.25F : uniform(rng));
  }
  const hmd_pte::KdTree tree(points, 5);
  EXPECT_EQ(tree.size(), 2000);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<float> query(5);
    for (auto& q : query) q = trial == 0 ? 0.25F : uniform(rng);
    std::vector<int64_t> found;
    tree.withinRadius(query.data(), 0.5F, [&](int64_t i, float) { found.push_back(i); });
    std::sort(found.begin(), found.end());
    std::vector<int64_t> expected;
    for (int64_t i = 0; i < 2000; ++i) {
      float squared = 0.0F;
      for (int d = 0; d < 5; ++d) {
        const float diff = points[static_cast<size_t>(i * 5 + d)] - query[static_cast<size_t>(d)];
        squared += diff * diff;
      }
      if (squared <= 0.25F) expected.push_back(i);
    }
    EXPECT_EQ(found, expected) << "trial " << trial;
  }
  const hmd_pte::KdTree empty({}, 3);
  int visits = 0;
  empty.withinRadius(points.data(), 1.0F, [&](int64_t, float) { ++visits; });
  EXPECT_EQ(visits, 0);
  EXPECT_THROW(hmd_pte::KdTree(std::vector<float>(7), 3), std::invalid_argument);
  EXPECT_THROW(hmd_pte::KdTree({}, 0), std::invalid_argument);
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

// The normalised full-state metric of locomotion PTE: steps and the D0-derived limit in units of
// each dimension's spread, so a jump in a narrow dimension (an angle) counts as much as one in a
// wide one (a velocity).
TEST(BridgeCheck, MeasuresStepsInUnitsOfTheDataSpreadWhenScaled) {
  const auto scene = hmd_sim::makeSceneAdapter("hopper");
  TrajectoryRecord r;
  r.obs_dim = 11;
  r.action_dim = 3;
  for (int t = 0; t < 4; ++t) {
    std::vector<float> s(11, 0.0F);
    s[0] = 1.25F;                              // torso height, healthy
    s[1] = 0.01F * static_cast<float>(t % 2);  // angle: spread 0.005
    s[5] = 1.0F * static_cast<float>(t % 2);   // x velocity: spread 0.5
    r.observations.insert(r.observations.end(), s.begin(), s.end());
    r.actions.insert(r.actions.end(), {0.0F, 0.0F, 0.0F});
    r.rewards.push_back(0.0F);
  }
  const std::vector<int> dims = scene->reachDims();
  const std::vector<double> scale = hmd_pte::spreadScale({r}, dims);
  ASSERT_EQ(scale.size(), dims.size());
  EXPECT_NEAR(scale[1], 1.0 / 0.005, 1e-3);
  EXPECT_NEAR(scale[5], 1.0 / 0.5, 1e-6);
  EXPECT_EQ(scale[2], 1.0);  // constant: unit scale, nothing divides by zero
  // Raw units: the velocity's step of 1 dominates; scaled, angle and velocity count 2 each.
  EXPECT_NEAR(BridgeCheck::largestStep({r}, dims), std::hypot(0.01, 1.0), 1e-6);
  EXPECT_NEAR(BridgeCheck::largestStep({r}, dims, scale), std::sqrt(8.0), 1e-4);
  // A bridge whose angle jumps 0.05 in one step: within a raw limit of 1.1, four spreads too
  // many for a scaled limit of 3.
  TrajectoryRecord jump = r;
  jump.observations[11 + 1] = 0.05F;
  jump.observations[11 + 5] = 0.0F;
  EXPECT_EQ(BridgeCheck(scene, 1.1).check(jump), BridgeVerdict::kValid);
  EXPECT_EQ(BridgeCheck(scene, 3.0, scale).check(jump), BridgeVerdict::kStep);
  EXPECT_THROW(BridgeCheck(scene, 3.0, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(hmd_pte::spreadScale({}, dims), std::invalid_argument);
}

// Walker2d's observation clips velocities at +-10 and many of its data states sit on the clip, so
// sampled bridges overshoot it; the stitcher projects them back (clip_to_observation_bounds).
TEST(BridgeCheck, ClampingToTheObservationBoundsTurnsAnOvershootIntoAStateTheSceneShows) {
  const auto scene = hmd_sim::makeSceneAdapter("walker2d");
  auto env = scene->makeEnv();
  const Eigen::VectorXd start = env->reset(hmd_sim::ResetRequest{});
  const hmd_sim::Bounds bounds = env->observationBounds();
  const int dim = static_cast<int>(start.size());
  const std::vector<float> low(bounds.low.data(), bounds.low.data() + dim);
  const std::vector<float> high(bounds.high.data(), bounds.high.data() + dim);
  const auto row = static_cast<size_t>(dim);
  const size_t foot_velocity = row - 1;  // the left foot's angular velocity, the last qvel
  ASSERT_EQ(high[foot_velocity], 10.0F);
  ASSERT_TRUE(std::isinf(high[0]));  // the torso height has no observation bound
  std::vector<float> path;
  for (int t = 0; t < 3; ++t) {
    for (int d = 0; d < dim; ++d) path.push_back(static_cast<float>(start[d]));
  }
  const BridgeCheck check(scene, 1e6);
  path[row + foot_velocity] = 10.3F;
  path[2 * row + foot_velocity] = -10.2F;
  path[row] = 7.0F;  // a height far above the data, but unbounded
  EXPECT_EQ(check.check(path.data(), dim, 0, 3), BridgeVerdict::kWall);
  hmd_pte::clampToBounds(path.data(), dim, 1, 2, low, high);
  EXPECT_EQ(path[row + foot_velocity], 10.0F);
  EXPECT_EQ(path[row], 7.0F);
  EXPECT_EQ(path[2 * row + foot_velocity], -10.2F);  // outside [first, last)
  EXPECT_EQ(check.check(path.data(), dim, 0, 2), BridgeVerdict::kValid);
  hmd_pte::clampToBounds(path.data(), dim, 0, 3, low, high);
  EXPECT_EQ(check.check(path.data(), dim, 0, 3), BridgeVerdict::kValid);
  // A NaN is not projected into range: the check still refuses it.
  path[row + 3] = std::nanf("");
  hmd_pte::clampToBounds(path.data(), dim, 0, 3, low, high);
  EXPECT_EQ(check.check(path.data(), dim, 0, 3), BridgeVerdict::kWall);
  EXPECT_THROW(hmd_pte::clampToBounds(path.data(), dim, 0, 3, {0.0F}, high), std::invalid_argument);
  std::vector<float> crossed = low;
  crossed[0] = 1.0F;
  std::vector<float> below = high;
  below[0] = 0.0F;
  EXPECT_THROW(hmd_pte::clampToBounds(path.data(), dim, 0, 3, crossed, below),
               std::invalid_argument);
}

TEST(BridgeCheck, ColumnsBothEndsAgreeOnAreHeldThroughTheBridgeAndOthersLeftAsSampled) {
  // Three columns, four rows: column 0 moves, column 1 (a goal) agrees at both ends, column 2
  // agrees only to within a float's last bit, which is a different value.
  std::vector<float> path = {0.0F, -0.69F,    1.0F,  //
                             0.2F, -0.69001F, 1.1F,  //
                             0.4F, -0.68998F, 0.9F,  //
                             0.6F, -0.69F,    std::nextafter(1.0F, 2.0F)};
  const std::vector<float> sampled = path;
  hmd_pte::holdAgreeingColumns(path.data(), 3, 4);
  for (int t = 0; t < 4; ++t) {
    EXPECT_EQ(path[static_cast<size_t>(t) * 3], sampled[static_cast<size_t>(t) * 3]) << t;
    EXPECT_EQ(path[static_cast<size_t>(t) * 3 + 1], -0.69F) << t;
    EXPECT_EQ(path[static_cast<size_t>(t) * 3 + 2], sampled[static_cast<size_t>(t) * 3 + 2]) << t;
  }
  // Two rows have no interior; nothing changes.
  std::vector<float> ends = {0.0F, 1.0F, 0.0F, 1.0F};
  hmd_pte::holdAgreeingColumns(ends.data(), 2, 2);
  EXPECT_EQ(ends, (std::vector<float>{0.0F, 1.0F, 0.0F, 1.0F}));
}

// Walker2d's data shows feet past their stops by more than the check's tolerance (MuJoCo's soft
// limits); between two data states only the free bridge states must fit.
TEST(BridgeCheck, BetweenDataStatesOnlyTheFreeStatesMustFitButEveryStepIsChecked) {
  const auto scene = hmd_sim::makeSceneAdapter("walker2d");
  const Eigen::VectorXd start = scene->makeEnv()->reset(hmd_sim::ResetRequest{});
  const int dim = static_cast<int>(start.size());
  const auto row = static_cast<size_t>(dim);
  const size_t right_foot = 4;  // observation index of foot_joint, range -45..45 deg
  std::vector<float> path;
  for (int t = 0; t < 4; ++t) {
    for (int d = 0; d < dim; ++d) path.push_back(static_cast<float>(start[d]));
  }
  path[right_foot] = 1.2F;          // the source's last state: 0.41 rad past the stop
  path[row + right_foot] = 0.785F;  // the free states at the stop
  path[2 * row + right_foot] = 0.785F;
  path[3 * row + right_foot] = 0.9F;  // the target's first state, 0.115 rad past it
  const BridgeCheck loose(scene, 1e6);
  EXPECT_EQ(loose.check(path.data(), dim, 0, 4), BridgeVerdict::kWall);
  EXPECT_EQ(loose.checkBetweenDataStates(path.data(), dim, 0, 4), BridgeVerdict::kValid);
  path[row + right_foot] = 1.0F;  // a free state past the stop is still refused
  EXPECT_EQ(loose.checkBetweenDataStates(path.data(), dim, 0, 4), BridgeVerdict::kWall);
  path[row + right_foot] = 0.785F;
  // The step out of the source's last state still counts: 0.415 rad, the others 0 and 0.115.
  const BridgeCheck tight(scene, 0.3);
  EXPECT_EQ(tight.checkBetweenDataStates(path.data(), dim, 0, 4), BridgeVerdict::kStep);
  path[3 * row + 2] = std::nanf("");  // and an end that is not finite is refused
  EXPECT_EQ(loose.checkBetweenDataStates(path.data(), dim, 0, 4), BridgeVerdict::kWall);
}
