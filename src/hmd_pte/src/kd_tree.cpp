#include "hmd_pte/kd_tree.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace hmd_pte {

KdTree::KdTree(std::vector<float> points, int dim) : points_(std::move(points)), dim_(dim) {
  if (dim_ < 1) throw std::invalid_argument("k-d tree: dim must be >= 1");
  if (points_.size() % static_cast<size_t>(dim_) != 0) {
    throw std::invalid_argument("k-d tree: " + std::to_string(points_.size()) +
                                " floats are not whole points of " + std::to_string(dim_));
  }
  order_.resize(points_.size() / static_cast<size_t>(dim_));
  std::iota(order_.begin(), order_.end(), 0);
  if (!order_.empty()) build(0, size());
}

int32_t KdTree::build(int64_t begin, int64_t end) {
  const auto id = static_cast<int32_t>(nodes_.size());
  nodes_.push_back({-1, 0.0F, begin, end, -1, -1});
  if (end - begin <= kLeafSize) return id;
  int widest = 0;
  float widest_spread = -1.0F;
  for (int d = 0; d < dim_; ++d) {
    float low = point(order_[static_cast<size_t>(begin)])[d];
    float high = low;
    for (int64_t i = begin; i < end; ++i) {
      const float v = point(order_[static_cast<size_t>(i)])[d];
      low = std::min(low, v);
      high = std::max(high, v);
    }
    if (high - low > widest_spread) {
      widest_spread = high - low;
      widest = d;
    }
  }
  if (!(widest_spread > 0.0F)) return id;  // identical points: one leaf
  const int64_t middle = begin + (end - begin) / 2;
  auto first = order_.begin() + begin;
  std::nth_element(first, order_.begin() + middle, order_.begin() + end, [&](int64_t a, int64_t b) {
    const float va = point(a)[widest];
    const float vb = point(b)[widest];
    return va < vb || (va == vb && a < b);
  });
  const float split = point(order_[static_cast<size_t>(middle)])[widest];
  const int32_t left = build(begin, middle);
  const int32_t right = build(middle, end);
  Node& node = nodes_[static_cast<size_t>(id)];
  node.split_dim = widest;
  node.split = split;
  node.left = left;
  node.right = right;
  return id;
}

void KdTree::withinRadius(const float* query, float radius,
                          const std::function<void(int64_t, float)>& visit) const {
  if (nodes_.empty()) return;
  const float limit = radius * radius;
  std::vector<int32_t> stack{0};
  while (!stack.empty()) {
    const Node& node = nodes_[static_cast<size_t>(stack.back())];
    stack.pop_back();
    if (node.split_dim < 0) {
      for (int64_t i = node.begin; i < node.end; ++i) {
        const int64_t index = order_[static_cast<size_t>(i)];
        const float* p = point(index);
        float squared = 0.0F;
        for (int d = 0; d < dim_ && squared <= limit; ++d) {
          squared += (p[d] - query[d]) * (p[d] - query[d]);
        }
        if (squared <= limit) visit(index, squared);
      }
      continue;
    }
    // Points left of the split are <= it, right ones >= it: visit a side only when the query's
    // ball reaches it. The right side is pushed first so the left is visited first.
    const float offset = query[node.split_dim] - node.split;
    if (offset >= -radius) stack.push_back(node.right);
    if (offset <= radius) stack.push_back(node.left);
  }
}

}  // namespace hmd_pte
