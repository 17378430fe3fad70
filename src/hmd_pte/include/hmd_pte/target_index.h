#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "hmd_pte/kd_tree.h"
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

//! Reachability of target heads in the scene's reach dimensions (SceneAdapter::reachDims(); Maze2D:
//! x, y; locomotion: the whole observation), each multiplied by its `scale` (empty: 1; a
//! normalised full-state distance takes 1 / the data's spread). With one or two dimensions, a
//! uniform grid of cells of side delta over them holds every target's first max_prefix + 1
//! states, so the filter looks at the 3 x 3 cells around each bridge state instead of scanning
//! all of T; with more, a k-d tree (KdTree) answers the same radius query. Both are exact: the
//! distance is Euclidean over all scaled reach dimensions.
class TargetIndex {
 public:
  //! Throws std::invalid_argument for an empty target set, a non-positive delta, no reach
  //! dimensions, a scale of another length or not positive and finite, or a target whose
  //! observation lacks one of the dimensions.
  TargetIndex(const std::vector<hmd_sim::TrajectoryRecord>& targets, int max_prefix, double delta,
              std::vector<int> reach_dims, std::vector<double> scale = {});

  //! Every target with a head state within delta of bridge positions [min_index, horizon), each
  //! with its closest pair, sorted by target. `bridge` is horizon x obs_dim, row-major.
  std::vector<TargetHit> reachable(const float* bridge, int horizon, int obs_dim,
                                   int min_index) const;

  int64_t targets() const { return targets_; }
  int64_t indexedStates() const { return static_cast<int64_t>(entries_.size()); }
  double delta() const { return delta_; }

 private:
  struct Entry {
    int32_t target;
    int32_t k;
  };
  int64_t cellKey(int64_t ix, int64_t iy) const { return ix * rows_ + iy; }
  //! The grid cell (ix, iy) of reach coordinates: the first two, y = 0 with one dimension.
  std::pair<int64_t, int64_t> cellOf(const float* coords) const;
  //! The scaled reach coordinates of one observation into `out`.
  void reachCoordinates(const float* observation, float* out) const;
  //! Keeps, per target, the closest entry within delta of `point` (bridge index j).
  void collectHits(const float* point, int j, std::unordered_map<int32_t, TargetHit>& best) const;

  double delta_;
  std::vector<int> dims_;
  std::vector<int> packed_dims_;  // 0 .. dims_.size() - 1: coordinates as coords_ holds them
  int64_t targets_;
  float min_x_ = 0.0F;
  float min_y_ = 0.0F;
  int64_t cols_ = 0;                 // cells along x
  int64_t rows_ = 0;                 // cells along y
  std::vector<int64_t> cell_start_;  // CSR: entries of cell c are [cell_start_[c], [c + 1])
  std::vector<Entry> entries_;
  std::vector<float> coords_;   // the grid's reach coordinates, entries_.size() x dims_.size()
  std::vector<float> scale_;    // per reach dimension
  std::optional<KdTree> tree_;  // more than two reach dimensions: the coordinates, entries_' order
};

}  // namespace hmd_pte
