#pragma once

#include <cstdint>
#include <functional>

#include "hmd_sim/scenes/maze2d/maze2d_spec.h"

namespace hmd_sim {

//! Mean and standard error of episode returns.
struct ReturnEstimate {
  double mean = 0.0;
  double stderr_ = 0.0;
  int episodes = 0;
};

struct ReferenceEstimate {
  ReturnEstimate random;  //!< ref_min: uniform random actions
  ReturnEstimate expert;  //!< ref_max: the waypoint controller
};

//! D4RL's recipe: `episodes` episodes of episode_steps steps from random starts to the scene's
//! fixed goal, no early stop; the return counts the steps that end within 0.5 of the goal.
ReferenceEstimate estimateReferenceScores(const Maze2dSpec& spec, int episodes, uint64_t seed,
                                          int threads,
                                          const std::function<void(int)>& progress = {});

}  // namespace hmd_sim
