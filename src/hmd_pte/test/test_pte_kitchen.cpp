// PTE on Kitchen's 10-step segments: a few scripted demonstrations relabelled as `partial` and cut
// into segments, the committed kitchen-partial stitcher, the family's settings file
// (config/kitchen-pte.yaml) with a test-sized budget. Kitchen has no reward head: stitched rewards
// are counted from the stitched states, and the goal half of every state stays the task set's.
#include <gtest/gtest.h>

#include <filesystem>

#include "hmd_pte/pte_run.h"
#include "hmd_sim/dataset_bag.h"
#include "hmd_sim/episode_segments.h"
#include "hmd_sim/scenes/kitchen/kitchen_dataset.h"

namespace fs = std::filesystem;
using namespace hmd_pte;
using hmd_sim::TrajectoryRecord;

namespace {

constexpr int kSegment = 10;
constexpr int kObsDim = 60;

}  // namespace

TEST(PteKitchen, StitchedTrajectoriesAreLabelledFromTheirStates) {
  torch::set_num_threads(1);
  const fs::path root =
      fs::temp_directory_path() / ("hmd_pte_kitchen_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  hmd_sim::KitchenPoolConfig pool;
  pool.transitions = 1500;
  pool.seed = 4;
  pool.threads = 1;
  const hmd_sim::KitchenSpec spec = hmd_sim::loadKitchenSpec("kitchen");
  const std::vector<TrajectoryRecord> base = hmd_sim::splitIntoSegments(
      hmd_sim::kitchenDataset(hmd_sim::collectKitchenPool(pool), "partial", spec), kSegment);
  hmd_sim::writeDatasetBag((root / "d0.bag").string(), base);

  PteRunSpec run;
  run.scene = "kitchen";
  run.base_bag = (root / "d0.bag").string();
  // The committed kitchen-partial stitcher and inverse dynamics (`make reproduce SCENE=kitchen
  // KIND=partial`): a stitcher trained for a test's minutes bridges outside the joint ranges.
  run.models_dir = std::string(HMD_PTE_DIR) + "/models/kitchen-partial-segments-pte";
  run.out_dir = (root / "pte").string();
  run.config = loadPteConfig(std::string(HMD_PTE_DIR) + "/config/kitchen-pte.yaml");
  run.config.rounds = 1;
  run.config.transitions = 0;
  run.config.stitches = 12;
  run.config.threads = 1;
  run.config.max_attempts_per_stitch = 400;
  run.config.stitch.batch = 32;
  run.config.stitch.delta = 1.0;  // a handful of demonstrations: a wider reach finds targets
  runPte(run);

  const auto stitched = hmd_sim::readDatasetBag(roundBagPath(run.out_dir, 1));
  ASSERT_EQ(stitched.size(), 12U);
  for (const auto& t : stitched) {
    ASSERT_EQ(t.observations.size(), static_cast<size_t>(t.length()) * kObsDim) << t.id;
    EXPECT_GE(t.length(), 2 * kSegment);
    // Every step's reward is the partial set's subtasks satisfied in the state after it.
    // The goal part of every stitched state is the task set's, exactly: a bridge holds the
    // columns its two data ends agree on.
    for (int step = 0; step < t.length(); ++step) {
      for (int d = kObsDim / 2; d < kObsDim; ++d) {
        ASSERT_EQ(t.observationAt(step)[d], t.observationAt(0)[d]) << t.id << " step " << step;
      }
    }
    TrajectoryRecord recount = t;
    ASSERT_TRUE(hmd_sim::labelKitchenRewards(recount, spec)) << t.id;
    EXPECT_EQ(recount.rewards, t.rewards) << t.id;
  }
  fs::remove_all(root);
}
