#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "hmd_planner/diffusion/lean_unet.h"
#include "hmd_planner/guidance/value_function.h"

namespace hmd_planner {

//! The value function's forward and its gradient with respect to the input window, written out
//! by hand for the guided sampler's small batches (16 candidates of 8 states for the
//! locomotion rows), where LibTorch's autograd spends most of a guide step on dispatch and on
//! recording the graph: the forward runs on the lean U-Net's layers (lean_layers.h) and keeps
//! what the backward needs, each block's normalised values, pre-activations and inverse
//! deviations; the backward applies the transposed convolutions, GroupNorm's and Mish's
//! derivatives and the residual sums in reverse. The time embedding does not depend on the
//! window, so it is computed once and never differentiated.
//!
//! Float32 throughout; matches ValueFunction::forward and autograd's gradient within the
//! tolerances test_value_guidance.cpp states, and refuses what the eager forward refuses with
//! the same messages. A snapshot of the weights; thread-safe (each call has its own buffers);
//! single-threaded inside a call.
class LeanValueGradient {
 public:
  explicit LeanValueGradient(ValueFunctionImpl& value);

  struct Result {
    torch::Tensor values;    //!< V(x, t) [B], as ValueFunction::forward
    torch::Tensor gradient;  //!< d V(x_b, t_b) / d x_b, [B, horizon, transition_dim]
  };
  //! x [B, horizon, transition_dim], t [B] integer steps.
  Result evaluate(const torch::Tensor& x, const torch::Tensor& t) const;

  //! Whether this path measured faster than autograd for a batch of windows (docs/throughput.md,
  //! "The value's gradient").
  bool fasterThanAutograd(int64_t batch) const;

  struct Level {  // two residual blocks, then the stride-2 convolution that halves the length
    LeanUNet::Residual first;
    LeanUNet::Residual second;
    LeanUNet::Conv down;
  };

 private:
  ValueConfig config_;
  ValueFunctionImpl& value_;  // for the input checks, shared with the eager path
  LeanUNet::Dense time1_, time2_, final1_, final2_;
  std::vector<Level> levels_;
  LeanUNet::Residual mid1_, mid2_;
  LeanUNet::Conv mid_down1_, mid_down2_;
};

}  // namespace hmd_planner
