#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "hmd_planner/diffusion/temporal_unet.h"

namespace hmd_planner {

//! The temporal U-Net's inference forward for the small batches of replanning and control,
//! without LibTorch's per-op dispatch and allocation: weights copied once into contiguous
//! arrays, every convolution one product over an im2col buffer with its bias folded in (our
//! register-blocked kernels up to Products::blocked_columns: 1024 on AVX-512, 256 on AVX2;
//! BLAS sgemm above), GroupNorm + Mish in one hand-written pass, the embeddings' MLPs once per
//! call. Float32 arithmetic throughout; it matches TemporalUNet::forward within 1e-4
//! (test_lean_unet.cpp) and refuses what the eager path refuses with the same messages.
//!
//! At a few columns the products are bound by reading the weights, so where every convolution
//! weight is exactly a float16 value (as in every model packed by hmd_pack_model) and the CPU
//! converts halves (F16C), the blocked kernels read them as halves: half the bytes, the same
//! float32 values, hence the same results.
//!
//! A snapshot: weights changed in the module afterwards are not seen. Thread-safe (each call
//! has its own buffers, as the evaluator's parallel episodes need); single-threaded inside a
//! call (its products are too small to split).
class LeanUNet {
 public:
  explicit LeanUNet(TemporalUNetImpl& net);

  //! x [B, H, transition_dim], t [B] (integer steps), level [B] (1-based) for level-conditioned
  //! networks; returns [B, H, transition_dim] like the eager forward.
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& t,
                        const torch::Tensor& level = {}) const;

  const UNetConfig& config() const { return config_; }

  //! Whether this forward measured faster than LibTorch's (at its best thread count) for a
  //! batch x length input, docs/throughput.md: with the AVX-512 kernels up to 1024 columns
  //! (Diffuser's 256-channel network at 384 columns included), AVX2's up to 256; with the portable
  //! kernel up to 48 columns, and to 1024 for networks at most 128 channels wide.
  bool fasterThanEager(int64_t batch, int64_t length) const;

  //! Whether the blocked kernels read the convolution weights as float16 (see above).
  bool halfWeights() const { return half_weights_; }
  //! Whether this CPU's kernels read float16 weights (F16C); which instruction set they use.
  static bool cpuReadsHalves();
  static const char* kernels();

  //! Activations live channel-major: row c holds B samples x L positions back to back.
  struct Activation {
    int channels = 0;
    int batch = 0;
    int length = 0;
    std::vector<float> data;
    float* row(int c) { return data.data() + static_cast<size_t>(c) * batch * length; }
    const float* row(int c) const { return data.data() + static_cast<size_t>(c) * batch * length; }
    //! Sample s's positions of channel c.
    float* sample(int c, int s) { return row(c) + static_cast<size_t>(s) * length; }
    const float* sample(int c, int s) const { return row(c) + static_cast<size_t>(s) * length; }
    void resize(int c, int b, int l);
  };

  //! A convolution as a matrix [out, in * kernel] applied to im2col columns; transposed ones
  //! gather their inputs per output position (x[i] feeds y[o] where o = i * stride - pad + k).
  struct Conv {
    int in = 0;
    int out = 0;
    int kernel = 1;
    int stride = 1;
    int padding = 0;
    bool transposed = false;
    int depth = 0;                      // in * kernel, rounded up to lean::kDepthAlignment
    std::vector<float> weight;          // [out][depth], zeros past in * kernel
    std::vector<uint16_t> half_weight;  // the same as float16 bits, where halfWeights()
    std::vector<float> bias;            // [out]
    int outputLength(int length) const;
  };
  struct Dense {
    int in = 0;
    int out = 0;
    std::vector<float> weight;  // [out][in]
    std::vector<float> bias;
  };
  struct Block {  // Conv1d -> GroupNorm(8) -> Mish
    Conv conv;
    std::vector<float> gamma;
    std::vector<float> beta;
  };
  struct Residual {  // block1 + embed(mish(embedding)), block2, + x or a 1x1 conv of x
    Block block1;
    Block block2;
    Dense embed;
    bool has_residual_conv = false;
    Conv residual;
  };
  struct PathLevel {
    Residual first;
    Residual second;
    bool resample = false;
    Conv resampler;  // stride-2 conv (down path) or transposed conv (up path)
  };

 private:
  struct Workspace {
    std::vector<float> columns;
    std::vector<float> embedding;  // mish(time [+ level] embedding), [B][dim]
    std::vector<float> hidden;
    std::vector<float> shift;  // one residual block's embedding projection, [B][out]
    // One block's GroupNorm affine per value, laid out as its activation.
    std::vector<float> norm_scale, norm_shift;
    Activation h, a, b, c, cat;
    std::vector<Activation> skips;
  };
  void conv(const Conv& c, const Activation& in, Activation& out, Workspace& w) const;
  void block(const Block& b, const Activation& in, Activation& out, Workspace& w) const;
  void residual(const Residual& r, const Activation& in, Activation& out, Workspace& w) const;
  void embed(const torch::Tensor& t, const torch::Tensor& level, int batch, Workspace& w) const;
  std::vector<Conv*> convolutions();

  UNetConfig config_;
  TemporalUNetImpl& net_;  // for the input checks, shared with the eager path
  Dense time1_, time2_, level1_, level2_;
  std::vector<PathLevel> downs_;
  Residual mid1_, mid2_;
  std::vector<PathLevel> ups_;
  Block final_block_;
  Conv final_conv_;
  bool half_weights_ = false;
};

}  // namespace hmd_planner
