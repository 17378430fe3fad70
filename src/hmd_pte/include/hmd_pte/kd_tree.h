#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace hmd_pte {

//! A static k-d tree over points in R^dim for exact radius queries: PTE's reachability filter in
//! full-state spaces (Hopper 11, Walker2d 17 dimensions), where a grid over two of them would
//! leave most of a million target heads in the cells around every query. Splits on the widest
//! dimension at the median; leaves hold up to kLeafSize points. Deterministic for given points.
class KdTree {
 public:
  static constexpr int kLeafSize = 16;

  //! `points` holds n x dim floats, row-major; copied. Throws std::invalid_argument for dim < 1
  //! or a size that is not a multiple of dim.
  KdTree(std::vector<float> points, int dim);

  //! Calls visit(index, squared distance) for every point within `radius` of `query` (dim
  //! floats), in the tree's deterministic order.
  void withinRadius(const float* query, float radius,
                    const std::function<void(int64_t, float)>& visit) const;

  int64_t size() const { return static_cast<int64_t>(order_.size()); }
  int dim() const { return dim_; }

 private:
  struct Node {
    int32_t split_dim = -1;  //!< -1: a leaf holding order_[begin, end)
    float split = 0.0F;
    int64_t begin = 0;
    int64_t end = 0;
    int32_t left = -1;
    int32_t right = -1;
  };
  int32_t build(int64_t begin, int64_t end);
  const float* point(int64_t index) const { return points_.data() + index * dim_; }

  std::vector<float> points_;
  int dim_;
  std::vector<int64_t> order_;  //!< point indices, grouped by leaf
  std::vector<Node> nodes_;
};

}  // namespace hmd_pte
