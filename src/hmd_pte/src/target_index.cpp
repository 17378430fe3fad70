#include "hmd_pte/target_index.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

#include "hmd_sim/reach_distance.h"

namespace hmd_pte {

TargetIndex::TargetIndex(const std::vector<hmd_sim::TrajectoryRecord>& targets, int max_prefix,
                         double delta, std::vector<int> reach_dims, std::vector<double> scale)
    : delta_(delta), dims_(std::move(reach_dims)), targets_(static_cast<int64_t>(targets.size())) {
  if (targets.empty()) throw std::invalid_argument("target index: the target set T is empty");
  if (!(delta > 0.0)) throw std::invalid_argument("target index: delta must be > 0");
  if (max_prefix < 0) throw std::invalid_argument("target index: max_prefix must be >= 0");
  if (dims_.empty()) throw std::invalid_argument("target index: no reach dimensions");
  if (*std::min_element(dims_.begin(), dims_.end()) < 0) {
    throw std::invalid_argument("target index: reach dimensions must be >= 0");
  }
  if (scale.empty()) scale.assign(dims_.size(), 1.0);
  if (scale.size() != dims_.size()) {
    throw std::invalid_argument("target index: " + std::to_string(scale.size()) + " scales for " +
                                std::to_string(dims_.size()) + " reach dimensions");
  }
  for (const double s : scale) {
    if (!(s > 0.0) || !std::isfinite(s)) {
      throw std::invalid_argument("target index: every scale must be positive and finite");
    }
    scale_.push_back(static_cast<float>(s));
  }
  const int widest = *std::max_element(dims_.begin(), dims_.end());
  const size_t width = dims_.size();
  packed_dims_.resize(width);
  std::iota(packed_dims_.begin(), packed_dims_.end(), 0);
  std::vector<Entry> raw;
  std::vector<float> raw_coords;
  float max_x = std::numeric_limits<float>::lowest();
  float max_y = std::numeric_limits<float>::lowest();
  min_x_ = min_y_ = std::numeric_limits<float>::max();
  for (size_t i = 0; i < targets.size(); ++i) {
    const auto& t = targets[i];
    if (t.obs_dim <= widest) {
      throw std::invalid_argument("target index: trajectory " + std::to_string(t.id) +
                                  " has obs_dim " + std::to_string(t.obs_dim) + ", expected > " +
                                  std::to_string(widest) + " (the scene's reach dimensions)");
    }
    const int head = std::min(max_prefix + 1, t.length());
    for (int k = 0; k < head; ++k) {
      raw.push_back({static_cast<int32_t>(i), k});
      raw_coords.resize(raw_coords.size() + width);
      float* c = raw_coords.data() + raw_coords.size() - width;
      reachCoordinates(t.observationAt(k), c);
      const float x = c[0];
      const float y = width >= 2 ? c[1] : 0.0F;
      min_x_ = std::min(min_x_, x);
      min_y_ = std::min(min_y_, y);
      max_x = std::max(max_x, x);
      max_y = std::max(max_y, y);
    }
  }
  if (raw.empty()) throw std::invalid_argument("target index: every target trajectory is empty");
  if (width > 2) {
    entries_ = std::move(raw);
    tree_.emplace(std::move(raw_coords), static_cast<int>(width));
    return;
  }
  cols_ = static_cast<int64_t>(std::floor((max_x - min_x_) / delta_)) + 1;
  rows_ = static_cast<int64_t>(std::floor((max_y - min_y_) / delta_)) + 1;
  std::vector<int64_t> key(raw.size());
  cell_start_.assign(static_cast<size_t>(cols_ * rows_ + 1), 0);
  for (size_t i = 0; i < raw.size(); ++i) {
    const auto [ix, iy] = cellOf(raw_coords.data() + i * width);
    key[i] = cellKey(ix, iy);
    ++cell_start_[static_cast<size_t>(key[i] + 1)];
  }
  for (size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  entries_.resize(raw.size());
  coords_.resize(raw_coords.size());
  std::vector<int64_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (size_t i = 0; i < raw.size(); ++i) {
    const auto slot = static_cast<size_t>(fill[static_cast<size_t>(key[i])]++);
    entries_[slot] = raw[i];
    std::copy_n(raw_coords.begin() + static_cast<std::ptrdiff_t>(i * width), width,
                coords_.begin() + static_cast<std::ptrdiff_t>(slot * width));
  }
}

std::pair<int64_t, int64_t> TargetIndex::cellOf(const float* coords) const {
  const float y = dims_.size() >= 2 ? coords[1] : 0.0F;
  return {static_cast<int64_t>(std::floor((coords[0] - min_x_) / delta_)),
          static_cast<int64_t>(std::floor((y - min_y_) / delta_))};
}

void TargetIndex::reachCoordinates(const float* observation, float* out) const {
  for (size_t d = 0; d < dims_.size(); ++d) out[d] = observation[dims_[d]] * scale_[d];
}

void TargetIndex::collectHits(const float* point, int j,
                              std::unordered_map<int32_t, TargetHit>& best) const {
  auto keep = [&](const Entry& entry, float d) {
    auto [it, inserted] = best.try_emplace(entry.target, TargetHit{entry.target, entry.k, j, d});
    if (!inserted && d < it->second.distance) it->second = {entry.target, entry.k, j, d};
  };
  if (tree_) {
    tree_->withinRadius(point, static_cast<float>(delta_), [&](int64_t e, float squared) {
      keep(entries_[static_cast<size_t>(e)], std::sqrt(squared));
    });
    return;
  }
  const auto limit = static_cast<float>(delta_);
  const auto [cx, cy] = cellOf(point);
  for (int64_t ix = std::max<int64_t>(0, cx - 1); ix <= std::min(cols_ - 1, cx + 1); ++ix) {
    for (int64_t iy = std::max<int64_t>(0, cy - 1); iy <= std::min(rows_ - 1, cy + 1); ++iy) {
      const int64_t c = cellKey(ix, iy);
      for (int64_t e = cell_start_[static_cast<size_t>(c)];
           e < cell_start_[static_cast<size_t>(c + 1)]; ++e) {
        const float d = hmd_sim::reachDistance(
            coords_.data() + static_cast<size_t>(e) * dims_.size(), point, packed_dims_);
        if (d <= limit) keep(entries_[static_cast<size_t>(e)], d);
      }
    }
  }
}

std::vector<TargetHit> TargetIndex::reachable(const float* bridge, int horizon, int obs_dim,
                                              int min_index) const {
  std::unordered_map<int32_t, TargetHit> best;
  const int widest = *std::max_element(dims_.begin(), dims_.end());
  if (obs_dim <= widest) {
    throw std::invalid_argument("target index: bridge obs_dim " + std::to_string(obs_dim) +
                                " lacks reach dimension " + std::to_string(widest));
  }
  std::vector<float> point(dims_.size());
  for (int j = std::max(0, min_index); j < horizon; ++j) {
    reachCoordinates(bridge + static_cast<size_t>(j) * static_cast<size_t>(obs_dim), point.data());
    collectHits(point.data(), j, best);
  }
  std::vector<TargetHit> hits;
  hits.reserve(best.size());
  for (const auto& [target, hit] : best) hits.push_back(hit);
  std::sort(hits.begin(), hits.end(),
            [](const TargetHit& a, const TargetHit& b) { return a.target < b.target; });
  return hits;
}

}  // namespace hmd_pte
