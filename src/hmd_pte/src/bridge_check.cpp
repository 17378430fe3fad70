#include "hmd_pte/bridge_check.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "hmd_sim/reach_distance.h"

namespace hmd_pte {
float scaledReachDistance(const float* a, const float* b, const std::vector<int>& dims,
                          const std::vector<double>& scale) {
  if (scale.empty()) return hmd_sim::reachDistance(a, b, dims);
  double squared = 0.0;
  for (size_t i = 0; i < dims.size(); ++i) {
    const double d = (static_cast<double>(a[dims[i]]) - b[dims[i]]) * scale[i];
    squared += d * d;
  }
  return static_cast<float>(std::sqrt(squared));
}

void holdAgreeingColumns(float* states, int obs_dim, int rows) {
  if (rows < 3) return;
  const auto columns = static_cast<size_t>(obs_dim);
  const float* first = states;
  const float* last = states + static_cast<size_t>(rows - 1) * columns;
  for (size_t d = 0; d < columns; ++d) {
    if (first[d] != last[d]) continue;
    for (int t = 1; t + 1 < rows; ++t) states[static_cast<size_t>(t) * columns + d] = first[d];
  }
}

void clampToBounds(float* states, int obs_dim, int first, int last, const std::vector<float>& low,
                   const std::vector<float>& high) {
  const auto columns = static_cast<size_t>(obs_dim);
  if (low.size() != columns || high.size() != columns) {
    throw std::invalid_argument("clamp to bounds: expected " + std::to_string(obs_dim) +
                                " low and high bounds, got " + std::to_string(low.size()) +
                                " and " + std::to_string(high.size()));
  }
  for (size_t d = 0; d < columns; ++d) {
    if (!(low[d] <= high[d])) {
      throw std::invalid_argument("clamp to bounds: column " + std::to_string(d) +
                                  " has low > high");
    }
  }
  for (int t = first; t < last; ++t) {
    float* s = states + static_cast<size_t>(t) * columns;
    for (size_t d = 0; d < columns; ++d) s[d] = std::clamp(s[d], low[d], high[d]);
  }
}

std::vector<double> spreadScale(const std::vector<hmd_sim::TrajectoryRecord>& records,
                                const std::vector<int>& dims) {
  std::vector<double> sum(dims.size(), 0.0);
  std::vector<double> sum_squares(dims.size(), 0.0);
  int64_t count = 0;
  for (const auto& r : records) {
    for (int t = 0; t < r.length(); ++t) {
      const float* s = r.observationAt(t);
      for (size_t i = 0; i < dims.size(); ++i) {
        sum[i] += s[dims[i]];
        sum_squares[i] += static_cast<double>(s[dims[i]]) * s[dims[i]];
      }
      ++count;
    }
  }
  if (count == 0) throw std::invalid_argument("spread scale: the records hold no states");
  std::vector<double> scale(dims.size());
  for (size_t i = 0; i < dims.size(); ++i) {
    const double mean = sum[i] / static_cast<double>(count);
    const double variance =
        std::max(0.0, sum_squares[i] / static_cast<double>(count) - mean * mean);
    scale[i] = variance > 1e-12 ? 1.0 / std::sqrt(variance) : 1.0;
  }
  return scale;
}

BridgeCheck::BridgeCheck(std::shared_ptr<const hmd_sim::SceneAdapter> scene, double max_step,
                         std::vector<double> scale)
    : scene_(std::move(scene)), scale_(std::move(scale)), max_step_(max_step) {
  if (!scene_) throw std::invalid_argument("bridge check: no scene");
  if (!(max_step > 0.0)) throw std::invalid_argument("bridge check: max_step must be > 0");
  reach_dims_ = scene_->reachDims();
  if (reach_dims_.empty()) {
    throw std::invalid_argument("bridge check: scene '" + scene_->scene() +
                                "' has no reach dimensions");
  }
  if (!scale_.empty() && scale_.size() != reach_dims_.size()) {
    throw std::invalid_argument("bridge check: " + std::to_string(scale_.size()) + " scales for " +
                                std::to_string(reach_dims_.size()) + " reach dimensions");
  }
  for (const double s : scale_) {
    if (!(s > 0.0) || !std::isfinite(s)) {
      throw std::invalid_argument("bridge check: every scale must be positive and finite");
    }
  }
}

BridgeVerdict BridgeCheck::check(const float* states, int obs_dim, int first, int last) const {
  return checkRows(states, obs_dim, first, last, first, last);
}

BridgeVerdict BridgeCheck::checkBetweenDataStates(const float* states, int obs_dim, int first,
                                                  int last) const {
  return checkRows(states, obs_dim, first, last, first + 1, last - 1);
}

BridgeVerdict BridgeCheck::checkRows(const float* states, int obs_dim, int first, int last,
                                     int fit_first, int fit_last) const {
  Eigen::VectorXd state(obs_dim);
  for (int t = first; t < last; ++t) {
    const float* s = states + static_cast<size_t>(t) * static_cast<size_t>(obs_dim);
    for (int d = 0; d < obs_dim; ++d) {
      if (!std::isfinite(s[d])) return BridgeVerdict::kWall;
      state[d] = s[d];
    }
    if (t >= fit_first && t < fit_last && !scene_->stateFits(state)) return BridgeVerdict::kWall;
    if (t > first && scaledReachDistance(s - obs_dim, s, reach_dims_, scale_) > max_step_) {
      return BridgeVerdict::kStep;
    }
  }
  return BridgeVerdict::kValid;
}

double BridgeCheck::largestStep(const std::vector<hmd_sim::TrajectoryRecord>& records,
                                const std::vector<int>& reach_dims,
                                const std::vector<double>& scale) {
  double largest = 0.0;
  for (const auto& r : records) {
    for (int t = 1; t < r.length(); ++t) {
      const float step =
          scaledReachDistance(r.observationAt(t - 1), r.observationAt(t), reach_dims, scale);
      largest = std::max(largest, static_cast<double>(step));
    }
  }
  return largest;
}

}  // namespace hmd_pte
