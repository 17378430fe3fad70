#pragma once

#include <torch/torch.h>

namespace hmd_planner {

//! Entries of a trajectory tensor [B, H, C] fixed to known values: applied to the noisy input
//! during training and after every sampling step, so the conditioned entries come out exactly.
//! Any time index and column range can be fixed: start and goal states, a prefix or a suffix
//! window, single coordinates.
class Inpainting {
 public:
  Inpainting() = default;
  Inpainting(int64_t batch, int64_t horizon, int64_t channels);

  //! x[b, t, first:first+values.size(-1)] = values[b] for all b (values [B, n] or [n]).
  Inpainting& set(int64_t t, int64_t first_column, const torch::Tensor& values);
  //! x[b, t, first:first+n] = values (values [n]) for one sample b only.
  Inpainting& setSample(int64_t b, int64_t t, int64_t first_column, const torch::Tensor& values);

  //! Overwrites the fixed entries of x (same shape as the mask) and returns it.
  torch::Tensor apply(const torch::Tensor& x) const;
  const torch::Tensor& mask() const { return mask_; }
  const torch::Tensor& values() const { return values_; }

 private:
  void requireShape(const char* what, int64_t t0, int64_t steps, int64_t first,
                    int64_t width) const;

  torch::Tensor mask_;
  torch::Tensor values_;
};

}  // namespace hmd_planner
