#pragma once

#include <torch/torch.h>

#include <cmath>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "hmd_planner/diffusion/lean_unet.h"

// The layers the lean forwards share (the U-Net's, lean_unet.cpp, and the value head's gradient,
// guidance/lean_value_gradient.cpp): weights copied out of a LibTorch module into LeanUNet's
// plain layouts, im2col and its adjoint, and the fused GroupNorm affine + Mish.
namespace hmd_planner::lean {

using Parameters = std::map<std::string, torch::Tensor>;

//! Every named parameter of `module`, by its dotted name.
Parameters parametersOf(torch::nn::Module& module);

//! Each throws std::logic_error naming a parameter the module does not have.
LeanUNet::Dense loadDense(const Parameters& p, const std::string& name);
LeanUNet::Conv loadConv(const Parameters& p, const std::string& name, int stride, int padding,
                        bool transposed = false);
LeanUNet::Block loadBlock(const Parameters& p, const std::string& name, int kernel);
LeanUNet::Residual loadResidual(const Parameters& p, const std::string& name, int kernel);

//! e^x for x in [-87, 20] to ~2e-7 relative: x = n ln2 + r with |r| <= ln2 / 2, a degree-6
//! Taylor polynomial for e^r, and 2^n built in the exponent bits. Plain arithmetic, so that the
//! loops calling it vectorise (libm's expf does not without -ffast-math).
inline float exponential(float x) {
  const float n = std::floor(x * 1.44269504f + 0.5f);
  const float r = (x - n * 0.693145752f) - n * 1.42860677e-6f;  // ln2 split in two
  float p = 1.0f / 720.0f;
  p = p * r + 1.0f / 120.0f;
  p = p * r + 1.0f / 24.0f;
  p = p * r + 1.0f / 6.0f;
  p = p * r + 0.5f;
  p = p * r + 1.0f;
  p = p * r + 1.0f;
  const int bits = (static_cast<int>(n) + 127) << 23;
  return p * __builtin_bit_cast(float, bits);
}

//! The eager path's sinusoidal embedding of every sample's diffusion step t [B] (sin half
//! first, sinusoidalStepEmbedding): [B][dim].
std::vector<float> sinusoidalEmbedding(const torch::Tensor& t, int dim);

//! x [B, L, C] as a channel-major activation, and back.
void toActivation(const torch::Tensor& x, LeanUNet::Activation& out);
torch::Tensor toTensor(const LeanUNet::Activation& a);

//! GroupNorm's statistics over channels [first, first + count) of sample s (every position):
//! the mean and 1 / sqrt(variance + 1e-5), accumulated in double as LibTorch does.
struct GroupStatistics {
  float mean = 0.0f;
  float inv_std = 1.0f;
};
GroupStatistics groupStatistics(const LeanUNet::Activation& a, int s, int first, int count);

//! v = mish(v * scale + shift) over n values.
void affineMish(float* v, int n, float scale, float shift);

//! v[i] = mish(v[i] * scale[i] + shift[i]) over n values: the same value as affineMish with
//! that scale and shift, bit for bit.
void affineMishEach(float* v, int n, const float* scale, const float* shift);

//! d[i] = mish'(u[i]) over n values (the value head's lean gradient).
void mishDerivatives(const float* u, float* d, int n);

//! grad_in[i] = grad_out[i] mish'(u[i]) over n values (trainingMish's backward).
void mishGradient(const float* u, const float* grad_out, float* grad_in, int n);

//! Below this many columns a product streams the weights once through our own dot-product
//! kernel; above it, OpenBLAS's sgemm (which repacks the weights on every call) is faster.
constexpr int kStreamingColumns = 48;

//! y += W x^T: W [rows][depth], x [columns][depth] (one row per column of y), y [rows][columns]
//! with row stride y_stride and column step y_step.
void product(const std::vector<float>& w, const float* x, float* y, int rows, int columns,
             int depth, ptrdiff_t y_stride, ptrdiff_t y_step);

//! y = W x + b for every sample: W [out][in], x [batch][in], y [batch][out].
void applyDense(const LeanUNet::Dense& d, const float* x, int batch, float* y);

//! The im2col buffer of convolution c over `in`: one row of c.depth values per output position
//! (batch-major), entry i * kernel + j the input of channel i that tap j sees there, zero
//! outside the sequence and past in * kernel.
void im2col(const LeanUNet::Conv& c, const LeanUNet::Activation& in, std::vector<float>& columns);

//! The adjoint of im2col: adds every entry of `columns` (laid out as im2col writes it for an
//! input of in.length positions) into the input position it was read from.
void addColumnsBack(const LeanUNet::Conv& c, const std::vector<float>& columns,
                    LeanUNet::Activation& in);

}  // namespace hmd_planner::lean
