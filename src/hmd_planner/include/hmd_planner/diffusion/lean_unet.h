#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "hmd_planner/diffusion/temporal_unet.h"

namespace hmd_planner {

//! The temporal U-Net's inference forward for the small batches of replanning and control,
//! without LibTorch's per-op dispatch and allocation: weights copied once into contiguous float
//! arrays, every convolution one BLAS sgemm over an im2col buffer with its bias folded in,
//! GroupNorm + Mish in one hand-written pass, the embeddings' MLPs once per call, and buffers
//! reused from call to call. Float32 throughout; it matches TemporalUNet::forward within 1e-4
//! (test_lean_unet.cpp) and refuses what the eager path refuses with the same messages.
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
  //! batch x length input, docs/throughput.md: always while the products stream their weights
  //! (<= 48 columns), and up to 1024 columns for networks at most 128 channels wide; LibTorch's
  //! oneDNN convolutions win on wider ones (Diffuser's 256 channels) at hundreds of columns.
  bool fasterThanEager(int64_t batch, int64_t length) const;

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
    std::vector<float> weight;  // [out][in * kernel]
    std::vector<float> bias;    // [out]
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
    Activation h, a, b, c, cat;
    std::vector<Activation> skips;
  };
  void conv(const Conv& c, const Activation& in, Activation& out, Workspace& w) const;
  void block(const Block& b, const Activation& in, Activation& out, Workspace& w) const;
  void residual(const Residual& r, const Activation& in, Activation& out, Workspace& w) const;
  void embed(const torch::Tensor& t, const torch::Tensor& level, int batch, Workspace& w) const;

  UNetConfig config_;
  TemporalUNetImpl& net_;  // for the input checks, shared with the eager path
  Dense time1_, time2_, level1_, level2_;
  std::vector<PathLevel> downs_;
  Residual mid1_, mid2_;
  std::vector<PathLevel> ups_;
  Block final_block_;
  Conv final_conv_;
};

}  // namespace hmd_planner
