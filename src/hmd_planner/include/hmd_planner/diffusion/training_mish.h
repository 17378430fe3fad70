#pragma once

#include <torch/torch.h>

namespace hmd_planner {

//! mish(x) = x tanh(softplus(x)) with its gradient, for training. LibTorch's CPU kernel takes a
//! tanh and a log1p per value in the forward and again in the backward, which at our networks'
//! widths is a third of a training step; this one takes one exponential each way
//! (lean::affineMish forward, lean::mishGradient backward), to ~1e-6 of LibTorch's values.
//! Float32 CPU tensors only (anything else goes to torch::mish); no second derivative.
torch::Tensor trainingMish(const torch::Tensor& x);

}  // namespace hmd_planner
