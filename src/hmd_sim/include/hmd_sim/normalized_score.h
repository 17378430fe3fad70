#pragma once

namespace hmd_sim {

//! Normalised score x100 = 100 * (R - min) / (max - min), as D4RL defines it.
struct ReferenceScores {
  double min = 0.0;  //!< return of a uniformly random policy
  double max = 0.0;  //!< return of the expert
  double normalize(double episode_return) const {
    return 100.0 * (episode_return - min) / (max - min);
  }
};

}  // namespace hmd_sim
