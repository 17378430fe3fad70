#include "hmd_planner/continuous_join.h"

#include <cmath>
#include <stdexcept>

#include "hmd_sim/maze2d_env.h"

namespace hmd_planner {
namespace {

bool continues(const hmd_sim::TrajectoryRecord& before, const hmd_sim::TrajectoryRecord& after,
               double max_position_gap) {
  if (before.scene != after.scene || before.obs_dim != after.obs_dim ||
      before.action_dim != after.action_dim || before.length() == 0 || after.length() == 0) {
    return false;
  }
  const float* last = before.observationAt(before.length() - 1);
  const float* first = after.observationAt(0);
  return std::hypot(first[0] - last[0], first[1] - last[1]) <= max_position_gap;
}

void append(hmd_sim::TrajectoryRecord* into, const hmd_sim::TrajectoryRecord& next) {
  into->observations.insert(into->observations.end(), next.observations.begin(),
                            next.observations.end());
  into->actions.insert(into->actions.end(), next.actions.begin(), next.actions.end());
  into->rewards.insert(into->rewards.end(), next.rewards.begin(), next.rewards.end());
}

}  // namespace

std::vector<hmd_sim::TrajectoryRecord> joinContinuous(
    std::vector<hmd_sim::TrajectoryRecord> records, double max_position_gap) {
  if (!(max_position_gap >= 0.0) || !std::isfinite(max_position_gap)) {
    throw std::invalid_argument("join: max_position_gap must be a finite distance >= 0");
  }
  std::vector<hmd_sim::TrajectoryRecord> joined;
  for (auto& record : records) {
    if (record.obs_dim < 2) {
      throw std::invalid_argument(
          "join: trajectories need positions in their first two "
          "observation columns, obs_dim is " +
          std::to_string(record.obs_dim));
    }
    if (!joined.empty() && continues(joined.back(), record, max_position_gap)) {
      append(&joined.back(), record);
    } else {
      joined.push_back(std::move(record));
    }
  }
  return joined;
}

double maze2dContinuationGap() {
  return 1.5 * std::sqrt(2.0) * hmd_sim::Maze2dPhysics::kMaxSpeed *
         hmd_sim::Maze2dPhysics::kTimestep;
}

}  // namespace hmd_planner
