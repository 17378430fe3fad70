#include "hmd_planner/training/continuous_join.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hmd_sim/reach_distance.h"

namespace hmd_planner {
namespace {

bool continues(const hmd_sim::TrajectoryRecord& before, const hmd_sim::TrajectoryRecord& after,
               double max_gap, const std::vector<int>& dims) {
  if (before.scene != after.scene || before.obs_dim != after.obs_dim ||
      before.action_dim != after.action_dim || before.length() == 0 || after.length() == 0) {
    return false;
  }
  const float* last = before.observationAt(before.length() - 1);
  const float* first = after.observationAt(0);
  return hmd_sim::reachDistance(first, last, dims) <= max_gap;
}

void append(hmd_sim::TrajectoryRecord* into, const hmd_sim::TrajectoryRecord& next) {
  into->observations.insert(into->observations.end(), next.observations.begin(),
                            next.observations.end());
  into->actions.insert(into->actions.end(), next.actions.begin(), next.actions.end());
  into->rewards.insert(into->rewards.end(), next.rewards.begin(), next.rewards.end());
}

}  // namespace

std::vector<hmd_sim::TrajectoryRecord> joinContinuous(
    std::vector<hmd_sim::TrajectoryRecord> records, double max_gap,
    const std::vector<int>& position_dims) {
  if (!(max_gap >= 0.0) || !std::isfinite(max_gap)) {
    throw std::invalid_argument("join: max_gap must be a finite distance >= 0");
  }
  if (position_dims.empty()) throw std::invalid_argument("join: position_dims is empty");
  const int widest = *std::max_element(position_dims.begin(), position_dims.end());
  if (*std::min_element(position_dims.begin(), position_dims.end()) < 0) {
    throw std::invalid_argument("join: position_dims must be observation columns >= 0");
  }
  std::vector<hmd_sim::TrajectoryRecord> joined;
  for (auto& record : records) {
    if (record.obs_dim <= widest) {
      throw std::invalid_argument("join: trajectory " + std::to_string(record.id) +
                                  " has obs_dim " + std::to_string(record.obs_dim) +
                                  ", position column " + std::to_string(widest) + " needs more");
    }
    if (!joined.empty() && continues(joined.back(), record, max_gap, position_dims)) {
      append(&joined.back(), record);
    } else {
      joined.push_back(std::move(record));
    }
  }
  return joined;
}

}  // namespace hmd_planner
