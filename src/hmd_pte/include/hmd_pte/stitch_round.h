#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "hmd_pte/pte_config.h"
#include "hmd_pte/stitcher.h"

namespace hmd_pte {

//! Progress inside a round, after every batch.
struct RoundProgress {
  int round = 0;
  int64_t accepted = 0;
  int64_t attempted = 0;
  int64_t transitions = 0;
  int64_t target = 0;  //!< the budget (stitches, or transitions)
  bool budget_is_transitions = false;
  double seconds = 0.0;
};
using RoundProgressFn = std::function<void(const RoundProgress&)>;

//! One PTE round: stitch sources drawn uniformly from the trajectories of S that did not end by
//! termination onto targets of T until the budget is met, batch by batch. Trajectory ids are (round
//! << 40) | i, so ids of all rounds are unique together; every trajectory carries `round` and the
//! run's seed.
struct StitchRoundResult {
  std::vector<hmd_sim::TrajectoryRecord> trajectories;
  StitchCounts counts;
};

//! Deterministic for the same inputs, seed and thread settings. Throws std::runtime_error when
//! the budget cannot be met within config.max_attempts_per_stitch attempts per stitch, naming
//! the refusal counts so the user can tell a too-small delta from a weak stitcher.
StitchRoundResult runStitchRound(Stitcher& stitcher,
                                 const std::vector<hmd_sim::TrajectoryRecord>& sources,
                                 const std::vector<hmd_sim::TrajectoryRecord>& targets,
                                 const TargetIndex& index, int round, const PteConfig& config,
                                 const RoundProgressFn& progress = {});

//! The seed of round r of a run (distinct per round, same for the same run seed).
uint64_t roundSeed(uint64_t run_seed, int round);

}  // namespace hmd_pte
