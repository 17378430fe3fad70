// The scripted Kitchen demonstrator, the D4RL-style datasets made from its pool, and the kitchen
// scene adapter.
#include <gtest/gtest.h>

#include <set>

#include "hmd_sim/scene_registry.h"
#include "hmd_sim/scenes/kitchen/kitchen_dataset.h"
#include "hmd_sim/scenes/kitchen/kitchen_demonstrator.h"
#include "hmd_sim/scenes/kitchen/kitchen_env.h"

using hmd_sim::KitchenDemonstrator;
using hmd_sim::KitchenEnv;
using hmd_sim::ResetRequest;

namespace {

ResetRequest seeded(uint64_t seed) {
  ResetRequest request;
  request.seed = seed;
  return request;
}

// One subtask alone from the start pose, observation noise on; whether it ended done.
bool attempt(const std::string& subtask, uint64_t seed, int* steps = nullptr) {
  KitchenEnv env("kitchen");
  env.setTerminateWhenDone(false);
  env.reset(seeded(seed));
  KitchenDemonstrator demonstrator(env, hmd_sim::KitchenDemoStyle{}, seed + 100);
  hmd_sim::TrajectoryRecord record;
  const bool done = demonstrator.run({subtask}, record).front();
  if (steps != nullptr) *steps = record.length();
  return done;
}

}  // namespace

TEST(KitchenDemonstrator, DoesEachSubtaskItScriptsFromTheStartPose) {
  // hmd_kitchen_demos --tries 30 measures the rates (docs/kitchen.md); here one seeded try each.
  for (const char* subtask :
       {"microwave", "kettle", "light_switch", "slide_cabinet", "bottom_burner", "top_burner"}) {
    int steps = 0;
    EXPECT_TRUE(attempt(subtask, 1, &steps)) << subtask;
    EXPECT_GT(steps, 20) << subtask;
    EXPECT_LT(steps, 280) << subtask;
  }
  EXPECT_THROW(attempt("dishes", 1), std::invalid_argument);
}

TEST(KitchenDemonstrator, ActsWithinTheActionBoxAndRecordsFullStates) {
  KitchenEnv env("kitchen");
  env.setTerminateWhenDone(false);
  env.reset(seeded(2));
  KitchenDemonstrator demonstrator(env, hmd_sim::KitchenDemoStyle{}, 2);
  hmd_sim::TrajectoryRecord record;
  demonstrator.run({"slide_cabinet"}, record);
  ASSERT_GT(record.length(), 0);
  EXPECT_EQ(record.obs_dim, 60);
  EXPECT_EQ(record.action_dim, 9);
  EXPECT_EQ(record.state_dim, 59);
  EXPECT_NO_THROW(hmd_sim::validateRecord(record, "demo"));
  for (const float a : record.actions) {
    EXPECT_GE(a, -1.0F);
    EXPECT_LE(a, 1.0F);
  }
  // The first recorded state is the start pose (the kettle's quaternion normalised).
  for (int i = 0; i < 26; ++i) {
    EXPECT_NEAR(record.stateAt(0)[i], env.spec().init_qpos[i], 2e-3) << i;
  }
  const Eigen::Vector4d quaternion(record.stateAt(0)[26], record.stateAt(0)[27],
                                   record.stateAt(0)[28], record.stateAt(0)[29]);
  EXPECT_NEAR(quaternion.norm(), 1.0, 1e-6);
}

TEST(KitchenPool, DrawsFourSubtasksNeverTheMixedSetAndSometimesTheCompleteSequence) {
  const hmd_sim::KitchenSpec spec = hmd_sim::loadKitchenSpec("kitchen");
  hmd_sim::KitchenPoolConfig config;
  const auto& mixed = spec.taskSet("mixed").subtasks;
  const std::set<std::string> mixed_set(mixed.begin(), mixed.end());
  int complete = 0;
  for (uint64_t index = 0; index < 500; ++index) {
    const auto sequence = hmd_sim::kitchenDemoSequence(config, spec, index);
    ASSERT_EQ(sequence.size(), 4U);
    const std::set<std::string> distinct(sequence.begin(), sequence.end());
    EXPECT_EQ(distinct.size(), 4U);
    EXPECT_NE(distinct, mixed_set) << index;
    EXPECT_EQ(distinct.count("hinge_cabinet"), 0U);
    complete += sequence == hmd_sim::kitchenCompleteSequence();
    EXPECT_EQ(sequence, hmd_sim::kitchenDemoSequence(config, spec, index));
  }
  EXPECT_GT(complete, 10);  // 6% of 500 is 30
  EXPECT_LT(complete, 60);
  config.subtasks = {"microwave", "kettle", "light_switch"};
  EXPECT_THROW(hmd_sim::kitchenDemoSequence(config, spec, 0), std::invalid_argument);
}

TEST(KitchenPool, IsTheSameForAnyThreadCountAndRelabelsAsD4rl) {
  hmd_sim::KitchenPoolConfig config;
  config.transitions = 500;
  config.seed = 11;
  config.threads = 1;
  const auto one = hmd_sim::collectKitchenPool(config);
  config.threads = 2;
  const auto two = hmd_sim::collectKitchenPool(config);
  ASSERT_EQ(one.size(), two.size());
  int64_t steps = 0;
  for (size_t k = 0; k < one.size(); ++k) {
    EXPECT_EQ(one[k].record, two[k].record) << k;
    steps += one[k].record.length();
  }
  EXPECT_GE(steps, 500);
  EXPECT_LT(steps - one.back().record.length(), 500);  // stops at the first past the target

  const hmd_sim::KitchenSpec spec = hmd_sim::loadKitchenSpec("kitchen");
  const auto partial = hmd_sim::kitchenDataset(one, "partial", spec);
  const auto mixed = hmd_sim::kitchenDataset(one, "mixed", spec);
  ASSERT_EQ(partial.size(), one.size());
  ASSERT_EQ(mixed.size(), one.size());
  KitchenEnv env("kitchen");
  for (size_t k = 0; k < partial.size(); ++k) {
    const auto& record = partial[k];
    EXPECT_TRUE(record.terminated);
    EXPECT_FLOAT_EQ(record.observationAt(0)[30 + 22], -0.75F);    // partial's microwave goal
    EXPECT_FLOAT_EQ(mixed[k].observationAt(0)[30 + 11], -0.88F);  // mixed's bottom burner
    // Reward t = partial's subtasks satisfied in observation t + 1.
    for (int t = 0; t + 1 < record.length(); ++t) {
      Eigen::VectorXd next(30);
      for (int i = 0; i < 30; ++i) next[i] = record.observationAt(t + 1)[i];
      int satisfied = 0;
      for (const auto& subtask : spec.taskSet("partial").subtasks) {
        satisfied += env.spec().subtaskSatisfied(subtask, next);
      }
      ASSERT_FLOAT_EQ(record.rewards[t], static_cast<float>(satisfied)) << k << " " << t;
    }
    // The adapter's labelling gives the same rewards (the last step from its own observation).
    hmd_sim::TrajectoryRecord relabelled = record;
    std::fill(relabelled.rewards.begin(), relabelled.rewards.end(), -1.0F);
    ASSERT_TRUE(hmd_sim::makeSceneAdapter("kitchen")->labelRewardsFromStates(relabelled));
    for (int t = 0; t + 1 < record.length(); ++t) {
      ASSERT_FLOAT_EQ(relabelled.rewards[t], record.rewards[t]) << t;
    }
    // And so does a record with no rewards yet, as the PTE stitcher builds one.
    hmd_sim::TrajectoryRecord stitched = record;
    stitched.rewards.clear();
    ASSERT_TRUE(hmd_sim::makeSceneAdapter("kitchen")->labelRewardsFromStates(stitched));
    ASSERT_EQ(stitched.length(), record.length());
    for (int t = 0; t + 1 < record.length(); ++t) {
      ASSERT_FLOAT_EQ(stitched.rewards[t], record.rewards[t]) << t;
    }
  }
  // complete keeps only the complete sequence's demonstrations that did all four, in order.
  std::vector<hmd_sim::KitchenDemo> with_complete = one;
  with_complete.push_back(one.front());
  with_complete.back().sequence = hmd_sim::kitchenCompleteSequence();
  with_complete.back().done = {true, true, true, true};
  with_complete.push_back(with_complete.back());
  with_complete.back().done[2] = false;  // missed the light switch
  with_complete.back().record.id = 999;
  const auto complete = hmd_sim::kitchenDataset(with_complete, "complete", spec);
  for (const auto& record : complete) {
    const auto it = std::find_if(with_complete.begin(), with_complete.end(),
                                 [&](const auto& demo) { return demo.record.id == record.id; });
    ASSERT_NE(it, with_complete.end());
    EXPECT_EQ(it->sequence, hmd_sim::kitchenCompleteSequence());
    EXPECT_EQ(it->done, (std::vector<bool>{true, true, true, true}));
  }
  EXPECT_GE(complete.size(), 1U);
  EXPECT_THROW(hmd_sim::kitchenDataset(one, "breakfast", spec), std::invalid_argument);
}

TEST(KitchenAdapter, ScoresTaskSetsAndJudgesPlansByJointRanges) {
  const auto kitchen = hmd_sim::makeSceneAdapter("kitchen");
  EXPECT_EQ(kitchen->family(), "kitchen");
  EXPECT_FALSE(kitchen->hasGoal());
  EXPECT_EQ(kitchen->evaluationTasks(), (std::vector<std::string>{"partial", "mixed", "complete"}));
  EXPECT_NEAR(kitchen->controlPeriod(), 0.08, 1e-12);
  const hmd_sim::EpisodeSetup setup = kitchen->evaluationEpisode("mixed", 3);
  ASSERT_EQ(setup.start.size(), 60);
  EXPECT_DOUBLE_EQ(setup.start[30 + 11], -0.88);
  EXPECT_EQ(setup.goal.size(), 0);
  EXPECT_THROW(kitchen->evaluationEpisode("lunch", 0), std::invalid_argument);
  EXPECT_THROW(kitchen->requireValidGoal(Eigen::VectorXd::Zero(30), "goal"), std::invalid_argument);
  Eigen::MatrixXd plan(2, 60);
  plan.row(0) = setup.start.transpose();
  plan.row(1) = setup.start.transpose();
  plan(1, 3) = 0.5;  // joint 4 ranges -3.07..-0.4
  EXPECT_DOUBLE_EQ(kitchen->planFeasibility(plan), 0.5);
  EXPECT_EQ(kitchen->reachDims().size(), 30U);
}

TEST(KitchenAdapter, TracesTheHandFromRecordedStates) {
  KitchenEnv env("kitchen");
  env.setTerminateWhenDone(false);
  env.reset(seeded(5));
  KitchenDemonstrator demonstrator(env, hmd_sim::KitchenDemoStyle{}, 5);
  hmd_sim::TrajectoryRecord record;
  demonstrator.run({"light_switch"}, record);
  const auto path = hmd_sim::makeSceneAdapter("kitchen")->tracePath(record);
  ASSERT_EQ(static_cast<int>(path.size()), record.length());
  // It starts at the start pose's hand and reaches the light switch's lever.
  EXPECT_LT((path.front() - Eigen::Vector3d(-0.432, 0.119, 2.024)).norm(), 0.02);
  double nearest = 1e9;
  for (const auto& p : path) {
    nearest = std::min(nearest, (p - Eigen::Vector3d(-0.374, 0.626, 2.28)).norm());
  }
  EXPECT_LT(nearest, 0.1);
  // A plan's observations put the hand where the same positions do (observations built from
  // the recorded positions, the goal part left at zero).
  const int nq = env.model()->nq;
  Eigen::MatrixXd planned = Eigen::MatrixXd::Zero(record.length(), env.obsDim());
  for (int t = 0; t < record.length(); ++t) {
    for (int i = 0; i < nq; ++i) planned(t, i) = record.stateAt(t)[i];
  }
  const auto kitchen = hmd_sim::makeSceneAdapter("kitchen");
  EXPECT_EQ(kitchen->planAnchorBody(), "");
  const auto hand = kitchen->planPoints(planned, 1, Eigen::Vector3d::Zero());
  ASSERT_EQ(hand.size(), path.size());
  for (size_t t = 0; t < path.size(); t += 25) EXPECT_LT((hand[t] - path[t]).norm(), 1e-9) << t;
  EXPECT_THROW(kitchen->planPoints(planned.leftCols(30), 1, Eigen::Vector3d::Zero()),
               std::invalid_argument);
  hmd_sim::TrajectoryRecord stateless = record;
  stateless.states.clear();
  stateless.state_dim = 0;
  EXPECT_THROW(hmd_sim::makeSceneAdapter("kitchen")->tracePath(stateless), std::invalid_argument);
}
