#pragma once

#include <hmd_msgs/Trajectory.h>
#include <hmd_msgs/TrajectoryV1.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "hmd_sim/trajectory_record.h"

namespace hmd_sim {

//! Topic that holds one hmd_msgs/Trajectory message per trajectory.
inline constexpr const char* kTrajectoryTopic = "/dataset/trajectory";

//! A dataset bag that cannot be written or read; the message names the file.
class DatasetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

hmd_msgs::Trajectory toMessage(const TrajectoryRecord& record);
TrajectoryRecord fromMessage(const hmd_msgs::Trajectory& message);
//! Reads the definition of bags written before December 2026 (no terminal flags, no states).
TrajectoryRecord fromLegacyMessage(const hmd_msgs::TrajectoryV1& message);

//! Writes an LZ4 bag under a temporary name in the same directory and renames it to `path` when
//! complete, so a killed run leaves either the whole bag or none. Message i is stamped
//! 1 s + i ms, so the same records always give the same bag.
void writeDatasetBag(const std::string& path, const std::vector<TrajectoryRecord>& records);

//! Reads every trajectory (hmd_msgs/Trajectory, or TrajectoryV1 from older bags), validating each;
//! throws DatasetError naming the file (and the message index) for a missing, truncated or foreign
//! bag.
std::vector<TrajectoryRecord> readDatasetBag(const std::string& path);

}  // namespace hmd_sim
