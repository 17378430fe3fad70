#pragma once

#include <vector>

#include "hmd_sim/trajectory_record.h"

namespace hmd_sim {

//! The extendable split: every episode cut into non-overlapping segments of `length` steps from
//! its start, the remainder dropped. Each segment is a kSegment trajectory with its parent's id
//! (episode_id) and first step (episode_offset), numbered from 0 in order; it is terminated
//! (truncated) only when its parent ended that way exactly at the segment's last step.
//! Throws std::invalid_argument for a length < 1.
std::vector<TrajectoryRecord> splitIntoSegments(const std::vector<TrajectoryRecord>& episodes,
                                                int length);

}  // namespace hmd_sim
