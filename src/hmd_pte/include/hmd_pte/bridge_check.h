#pragma once

#include <vector>

#include "hmd_sim/maze_layout.h"
#include "hmd_sim/trajectory_record.h"

namespace hmd_pte {

//! Why a sampled bridge is refused.
enum class BridgeVerdict { kValid, kWall, kStep };

//! What a stitched trajectory must satisfy: every position fits the agent in free space
//! (hmd_sim::fitsAt) and no two consecutive positions lie further apart than max_step, the largest
//! move the dynamics allow per step.
class BridgeCheck {
 public:
  BridgeCheck(hmd_sim::MazeLayout layout, double max_step);

  //! States rows [first, last) of a rows x obs_dim array; steps are checked between consecutive
  //! rows of that range.
  BridgeVerdict check(const float* states, int obs_dim, int first, int last) const;
  BridgeVerdict check(const hmd_sim::TrajectoryRecord& record) const {
    return check(record.observations.data(), record.obs_dim, 0, record.length());
  }
  double maxStep() const { return max_step_; }

  //! Largest position change between consecutive states in the records.
  static double largestStep(const std::vector<hmd_sim::TrajectoryRecord>& records);

 private:
  hmd_sim::MazeLayout layout_;
  double max_step_;
};

}  // namespace hmd_pte
