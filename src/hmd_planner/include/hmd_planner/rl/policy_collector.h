#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hmd_planner/rl/replay_buffer.h"
#include "hmd_sim/trajectory_record.h"

namespace hmd_planner {

//! Episodes of a policy on a locomotion scene, as D4RL collected its Gym-MuJoCo datasets.
struct PolicyCollectConfig {
  std::string scene;
  std::string actor_file;      //!< a SAC actor (actor.pt); empty: uniform random actions
  int hidden = 256;            //!< the actor's hidden width
  bool deterministic = false;  //!< D4RL samples from the policy; true uses its mean
  int64_t transitions = 1000000;
  uint64_t seed = 0;
  int threads = 2;
};

//! Runs whole episodes (episode k from seed mix(seed, k)) until `transitions` steps, the last one
//! cut there (neither terminated nor truncated, as D4RL's last episode). One kEpisode record per
//! episode with the full simulator state before every step, in episode order whatever the
//! thread count. Throws std::invalid_argument for a non-locomotion scene or a bad actor file.
std::vector<hmd_sim::TrajectoryRecord> collectPolicyEpisodes(
    const PolicyCollectConfig& config, const std::function<void(int64_t)>& progress = {});

//! The first `transitions` transitions a SAC run added to its replay buffer (its checkpoint's
//! buffer.bin), cut into episodes at its terminations and time limits: D4RL's medium-replay.
//! Throws std::invalid_argument when the buffer holds fewer, or has wrapped around.
std::vector<hmd_sim::TrajectoryRecord> episodesFromReplayBuffer(const ReplayBuffer& buffer,
                                                                int64_t transitions,
                                                                const std::string& scene,
                                                                uint64_t seed);

}  // namespace hmd_planner
