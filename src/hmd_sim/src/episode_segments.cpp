#include "hmd_sim/episode_segments.h"

#include <stdexcept>
#include <string>

namespace hmd_sim {
namespace {

template <typename T>
std::vector<T> rowsOf(const std::vector<T>& values, int first, int count, int width) {
  const auto begin = values.begin() + static_cast<std::ptrdiff_t>(first) * width;
  return {begin, begin + static_cast<std::ptrdiff_t>(count) * width};
}

}  // namespace

std::vector<TrajectoryRecord> splitIntoSegments(const std::vector<TrajectoryRecord>& episodes,
                                                int length) {
  if (length < 1) {
    throw std::invalid_argument("segment length must be >= 1, got " + std::to_string(length));
  }
  std::vector<TrajectoryRecord> segments;
  for (const TrajectoryRecord& episode : episodes) {
    const int count = episode.length() / length;
    for (int k = 0; k < count; ++k) {
      const int first = k * length;
      TrajectoryRecord segment;
      segment.scene = episode.scene;
      segment.id = segments.size();
      segment.obs_dim = episode.obs_dim;
      segment.action_dim = episode.action_dim;
      segment.observations = rowsOf(episode.observations, first, length, episode.obs_dim);
      segment.actions = rowsOf(episode.actions, first, length, episode.action_dim);
      segment.rewards = rowsOf(episode.rewards, first, length, 1);
      segment.goal = episode.goal;
      segment.source = TrajectorySource::kSegment;
      segment.seed = episode.seed;
      segment.state_dim = episode.state_dim;
      segment.states = rowsOf(episode.states, first, length, episode.state_dim);
      segment.episode_id = episode.id;
      segment.episode_offset = static_cast<uint32_t>(first);
      const bool ends_episode = first + length == episode.length();
      segment.terminated = ends_episode && episode.terminated;
      segment.truncated = ends_episode && episode.truncated;
      segments.push_back(std::move(segment));
    }
  }
  return segments;
}

}  // namespace hmd_sim
