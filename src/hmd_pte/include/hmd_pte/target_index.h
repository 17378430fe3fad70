#pragma once

#include <cstdint>
#include <vector>

#include "hmd_sim/trajectory_record.h"

namespace hmd_pte {

//! A target trajectory a bridge passes close to: its state k (k <= max_prefix) is the one closest
//! to the bridge, reached at bridge index bridge_index.
struct TargetHit {
  int32_t target = 0;  //!< index into the indexed target set
  int32_t k = 0;
  int32_t bridge_index = 0;
  float distance = 0.0F;
};

//! Uniform grid over the (x, y) positions of every target's first max_prefix + 1 states, with
//! cells of side delta, so the reachability filter looks at the 3 x 3 cells around each bridge
//! state instead of scanning all of T.
class TargetIndex {
 public:
  //! Throws std::invalid_argument for an empty target set or a non-positive delta.
  TargetIndex(const std::vector<hmd_sim::TrajectoryRecord>& targets, int max_prefix, double delta);

  //! Every target with a head state within delta of bridge positions [min_index, horizon), each
  //! with its closest pair, sorted by target. `bridge` is horizon x obs_dim, row-major.
  std::vector<TargetHit> reachable(const float* bridge, int horizon, int obs_dim,
                                   int min_index) const;

  int64_t targets() const { return targets_; }
  int64_t indexedStates() const { return static_cast<int64_t>(entries_.size()); }
  double delta() const { return delta_; }

 private:
  struct Entry {
    float x;
    float y;
    int32_t target;
    int32_t k;
  };
  int64_t cellKey(int64_t ix, int64_t iy) const { return ix * rows_ + iy; }

  double delta_;
  int64_t targets_;
  float min_x_ = 0.0F;
  float min_y_ = 0.0F;
  int64_t cols_ = 0;                 // cells along x
  int64_t rows_ = 0;                 // cells along y
  std::vector<int64_t> cell_start_;  // CSR: entries of cell c are [cell_start_[c], [c + 1])
  std::vector<Entry> entries_;
};

}  // namespace hmd_pte
