#include "hmd_sim/trajectory_record.h"

#include <stdexcept>

namespace hmd_sim {

bool TrajectoryRecord::operator==(const TrajectoryRecord& other) const {
  return scene == other.scene && id == other.id && obs_dim == other.obs_dim &&
         action_dim == other.action_dim && observations == other.observations &&
         actions == other.actions && rewards == other.rewards && goal == other.goal &&
         source == other.source && round == other.round && parent_ids == other.parent_ids &&
         seed == other.seed && terminated == other.terminated && truncated == other.truncated &&
         state_dim == other.state_dim && states == other.states && episode_id == other.episode_id &&
         episode_offset == other.episode_offset;
}

void validateRecord(const TrajectoryRecord& record, const std::string& where) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument(where + ": " + what);
  };
  if (record.obs_dim <= 0) fail("obs_dim must be positive");
  if (record.action_dim <= 0) fail("action_dim must be positive");
  const size_t length = record.rewards.size();
  if (length == 0) fail("trajectory is empty");
  if (record.observations.size() != length * static_cast<size_t>(record.obs_dim)) {
    fail("observations has " + std::to_string(record.observations.size()) +
         " values, expected length x obs_dim = " +
         std::to_string(length * static_cast<size_t>(record.obs_dim)));
  }
  if (record.actions.size() != length * static_cast<size_t>(record.action_dim)) {
    fail("actions has " + std::to_string(record.actions.size()) +
         " values, expected length x action_dim = " +
         std::to_string(length * static_cast<size_t>(record.action_dim)));
  }
  if (record.state_dim < 0) fail("state_dim must not be negative");
  if (record.states.size() != length * static_cast<size_t>(record.state_dim)) {
    fail("states has " + std::to_string(record.states.size()) +
         " values, expected length x state_dim = " +
         std::to_string(length * static_cast<size_t>(record.state_dim)));
  }
  if (record.terminated && record.truncated) fail("terminated and truncated are exclusive");
  if (static_cast<uint8_t>(record.source) > static_cast<uint8_t>(TrajectorySource::kSegment)) {
    fail("source must be one of 0..4 (hmd_msgs/Trajectory SOURCE_*), got " +
         std::to_string(static_cast<unsigned>(record.source)));
  }
}

}  // namespace hmd_sim
