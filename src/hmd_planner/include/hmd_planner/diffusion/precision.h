#pragma once

#include <torch/torch.h>

#include <string>

namespace hmd_planner {

//! Arithmetic precision of a network's convolutions and linear layers. Weights, optimizer state,
//! normalisation, activations and losses stay float32 in both: kBFloat16 casts a layer's input
//! and weights to bfloat16 just around the matrix product (oneDNN's AVX-512 BF16 kernels) and
//! its output back. LibTorch 1.13's CPU autocast cannot do this for us: it fails on group_norm
//! with mixed dtypes and has no bfloat16 mish kernel.
enum class Precision { kFloat32, kBFloat16 };

//! "fp32" or "bf16"; throws std::invalid_argument naming `where` and the accepted values.
Precision parsePrecision(const std::string& text, const std::string& where);
const char* precisionName(Precision precision);

//! Whether this CPU multiplies bfloat16 in hardware (AVX-512 BF16, from /proc/cpuinfo). Without
//! it oneDNN emulates bf16 and kBFloat16 is slower and coarser than float32 (docs/throughput.md).
bool cpuHasNativeBf16();

//! Rounds every parameter of `module` in place to the nearest float16 value: the weights a model
//! packed by hmd_pack_model (fp16 storage) loads with, which the lean U-Net reads as halves.
void roundParametersToFloat16(torch::nn::Module& module);

//! The layer applied at `precision`; the result is float32 either way.
torch::Tensor applyConv1d(torch::nn::Conv1dImpl& conv, const torch::Tensor& x, Precision precision);
torch::Tensor applyConvTranspose1d(torch::nn::ConvTranspose1dImpl& conv, const torch::Tensor& x,
                                   Precision precision);
torch::Tensor applyLinear(torch::nn::LinearImpl& linear, const torch::Tensor& x,
                          Precision precision);

}  // namespace hmd_planner
