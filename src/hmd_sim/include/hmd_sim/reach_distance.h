#pragma once

#include <cmath>
#include <vector>

namespace hmd_sim {

//! Euclidean distance between two observations over the scene's reach dimensions
//! (SceneAdapter::reachDims), in float as the recorded observations are. Two dimensions go through
//! std::hypot, which Maze2D's joins, PTE indices and bridge checks were computed with.
inline float reachDistance(const float* a, const float* b, const std::vector<int>& dims) {
  if (dims.size() == 2) return std::hypot(a[dims[0]] - b[dims[0]], a[dims[1]] - b[dims[1]]);
  float squared = 0.0F;
  for (const int d : dims) squared += (a[d] - b[d]) * (a[d] - b[d]);
  return std::sqrt(squared);
}

}  // namespace hmd_sim
