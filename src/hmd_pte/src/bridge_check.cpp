#include "hmd_pte/bridge_check.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hmd_sim/maze2d_env.h"

namespace hmd_pte {

BridgeCheck::BridgeCheck(hmd_sim::MazeLayout layout, double max_step)
    : layout_(std::move(layout)), max_step_(max_step) {
  if (!(max_step > 0.0)) throw std::invalid_argument("bridge check: max_step must be > 0");
}

BridgeVerdict BridgeCheck::check(const float* states, int obs_dim, int first, int last) const {
  for (int t = first; t < last; ++t) {
    const float* s = states + static_cast<size_t>(t) * static_cast<size_t>(obs_dim);
    if (!hmd_sim::fitsAt(layout_, Eigen::Vector2d(s[0], s[1]))) return BridgeVerdict::kWall;
    if (t > first) {
      const float* p = s - obs_dim;
      if (std::hypot(s[0] - p[0], s[1] - p[1]) > max_step_) return BridgeVerdict::kStep;
    }
  }
  return BridgeVerdict::kValid;
}

double BridgeCheck::largestStep(const std::vector<hmd_sim::TrajectoryRecord>& records) {
  double largest = 0.0;
  for (const auto& r : records) {
    for (int t = 1; t < r.length(); ++t) {
      const float* s = r.observationAt(t);
      const float* p = r.observationAt(t - 1);
      largest = std::max(largest, static_cast<double>(std::hypot(s[0] - p[0], s[1] - p[1])));
    }
  }
  return largest;
}

}  // namespace hmd_pte
