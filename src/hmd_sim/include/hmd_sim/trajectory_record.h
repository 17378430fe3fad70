#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hmd_sim {

//! Where a trajectory came from; the values match hmd_msgs/Trajectory SOURCE_*.
enum class TrajectorySource : uint8_t {
  kBase = 0,
  kStandard = 1,
  kPte = 2,
  kEpisode = 3,
  kSegment = 4
};

//! One trajectory in memory, laid out exactly like hmd_msgs/Trajectory (row-major float arrays).
struct TrajectoryRecord {
  std::string scene;
  uint64_t id = 0;
  int obs_dim = 0;
  int action_dim = 0;
  std::vector<float> observations;  //!< length() x obs_dim
  std::vector<float> actions;       //!< length() x action_dim
  std::vector<float> rewards;       //!< length()
  std::vector<float> goal;
  TrajectorySource source = TrajectorySource::kBase;
  uint32_t round = 0;
  std::vector<uint64_t> parent_ids;
  uint64_t seed = 0;
  bool terminated = false;      //!< the task ended the episode after the last action
  bool truncated = false;       //!< the time limit ended the episode after the last action
  int state_dim = 0;            //!< 0: the observation is the full state
  std::vector<float> states;    //!< length() x state_dim, full simulator state before each step
  uint64_t episode_id = 0;      //!< kSegment: the id of the episode it was cut from
  uint32_t episode_offset = 0;  //!< kSegment: its first step within that episode

  int length() const { return static_cast<int>(rewards.size()); }
  const float* observationAt(int t) const {
    return observations.data() + static_cast<size_t>(t) * static_cast<size_t>(obs_dim);
  }
  const float* stateAt(int t) const {
    return states.data() + static_cast<size_t>(t) * static_cast<size_t>(state_dim);
  }
  bool operator==(const TrajectoryRecord& other) const;
};

//! Throws std::invalid_argument unless the array sizes agree with length and dims; `where` names
//! the trajectory in the message.
void validateRecord(const TrajectoryRecord& record, const std::string& where);

}  // namespace hmd_sim
