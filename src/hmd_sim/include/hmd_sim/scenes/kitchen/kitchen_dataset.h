#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hmd_sim/scenes/kitchen/kitchen_demonstrator.h"
#include "hmd_sim/scenes/kitchen/kitchen_spec.h"
#include "hmd_sim/trajectory_record.h"

namespace hmd_sim {

//! One scripted demonstration of the pool: the subtasks it attempted, in order, and what it did.
struct KitchenDemo {
  std::vector<std::string> sequence;
  std::vector<bool> done;   //!< per attempted subtask: satisfied when its program ended
  TrajectoryRecord record;  //!< observations, actions, states; rewards relabelled per dataset
  Eigen::VectorXd final_observation;  //!< the observation after the last action
};

//! How the pool is drawn (D4RL's kitchen_demos_multitask: each demonstration a sequence of four
//! subtasks; here drawn by the seed).
struct KitchenPoolConfig {
  int64_t transitions = 137'000;  //!< the pool grows demonstration by demonstration past this
  uint64_t seed = 0;
  int threads = 2;
  KitchenDemoStyle style;
  //! Share of demonstrations that do the complete dataset's sequence in its order (microwave,
  //! kettle, light switch, slide cabinet); the rest draw four distinct subtasks at random.
  double complete_share = 0.06;
  //! Subtasks drawn from; the hinge cabinet is left out (docs/kitchen.md: the demonstrator does
  //! not open it).
  std::vector<std::string> subtasks = {"microwave",     "kettle",        "light_switch",
                                       "slide_cabinet", "bottom_burner", "top_burner"};
};

//! The complete dataset's sequence (D4RL: demos in *microwave_kettle_switch_slide folders).
std::vector<std::string> kitchenCompleteSequence();

//! The sequence demonstration `index` of a pool attempts: the complete sequence for a
//! `complete_share` of indices, otherwise four distinct subtasks in random order, never the mixed
//! task set's four (D4RL's mixed data holds no demonstration of all of them). Deterministic in
//! (seed, index). Throws std::invalid_argument when fewer than four subtasks are configured.
std::vector<std::string> kitchenDemoSequence(const KitchenPoolConfig& config,
                                             const KitchenSpec& spec, uint64_t index);

//! Runs demonstrations 0, 1, ... (each from the start pose, observation noise on, seeded by
//! (seed, index)) until they hold `transitions` steps; the same for any thread count.
//! `progress` (if set) receives the steps collected so far.
std::vector<KitchenDemo> collectKitchenPool(const KitchenPoolConfig& config,
                                            const std::function<void(int64_t)>& progress = {});

//! The kitchen datasets D4RL made from its pool, by kind:
//! - partial: every demonstration, task set partial;
//! - mixed: every demonstration, task set mixed;
//! - complete: only demonstrations of the complete sequence that did all four, task set complete.
//! Each step's reward is the number of the task set's subtasks satisfied in the (noisy) object
//! observation after it, the goal part of every observation is the task set's goal, and a
//! demonstration is terminal on its last step. Throws std::invalid_argument for another kind.
std::vector<TrajectoryRecord> kitchenDataset(const std::vector<KitchenDemo>& pool,
                                             const std::string& kind, const KitchenSpec& spec);

//! Sets record.rewards from its observations for the task set named by their goal part (as
//! kitchenDataset labels them; the last step's next observation is unknown, so it is labelled
//! from its own). Returns false, changing nothing, when the goal part matches no task set.
bool labelKitchenRewards(TrajectoryRecord& record, const KitchenSpec& spec);

}  // namespace hmd_sim
