#include "hmd_pte/bridge_check.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "hmd_sim/reach_distance.h"

namespace hmd_pte {
BridgeCheck::BridgeCheck(std::shared_ptr<const hmd_sim::SceneAdapter> scene, double max_step)
    : scene_(std::move(scene)), max_step_(max_step) {
  if (!scene_) throw std::invalid_argument("bridge check: no scene");
  if (!(max_step > 0.0)) throw std::invalid_argument("bridge check: max_step must be > 0");
  reach_dims_ = scene_->reachDims();
  if (reach_dims_.empty()) {
    throw std::invalid_argument("bridge check: scene '" + scene_->scene() +
                                "' has no reach dimensions");
  }
}

BridgeVerdict BridgeCheck::check(const float* states, int obs_dim, int first, int last) const {
  Eigen::VectorXd state(obs_dim);
  for (int t = first; t < last; ++t) {
    const float* s = states + static_cast<size_t>(t) * static_cast<size_t>(obs_dim);
    for (int d = 0; d < obs_dim; ++d) state[d] = s[d];
    if (!scene_->stateFits(state)) return BridgeVerdict::kWall;
    if (t > first && hmd_sim::reachDistance(s - obs_dim, s, reach_dims_) > max_step_) {
      return BridgeVerdict::kStep;
    }
  }
  return BridgeVerdict::kValid;
}

double BridgeCheck::largestStep(const std::vector<hmd_sim::TrajectoryRecord>& records,
                                const std::vector<int>& reach_dims) {
  double largest = 0.0;
  for (const auto& r : records) {
    for (int t = 1; t < r.length(); ++t) {
      const float step =
          hmd_sim::reachDistance(r.observationAt(t - 1), r.observationAt(t), reach_dims);
      largest = std::max(largest, static_cast<double>(step));
    }
  }
  return largest;
}

}  // namespace hmd_pte
