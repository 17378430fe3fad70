#pragma once

#include <torch/torch.h>

#include <string>
#include <vector>

#include "hmd_planner/diffusion/precision.h"

namespace hmd_planner {

//! Every Conv1d block normalises with GroupNorm over this many groups, as Diffuser.
constexpr int kGroupNormGroups = 8;

//! Shape of Diffuser's temporal U-Net (docs/diffusion-core.md).
struct UNetConfig {
  int transition_dim = 6;               //!< channels of one time step (actions first, then obs)
  int base_dim = 32;                    //!< channels of the first level; also the time embedding
  std::vector<int> dim_mults{1, 4, 8};  //!< channel multiplier of each resolution level
  int kernel_size = 5;
  int num_levels = 0;  //!< > 0: HM-Diffuser level conditioning over this many plan levels
};

//! Diffuser's sinusoidal embedding of integer diffusion steps [B] -> [B, dim], sin half first
//! (the U-Net and the value function read the step the same way).
torch::Tensor sinusoidalStepEmbedding(const torch::Tensor& t, int dim);

//! Conv1d(k) -> GroupNorm(8) -> Mish.
class Conv1dBlockImpl : public torch::nn::Module {
 public:
  Conv1dBlockImpl(int in_channels, int out_channels, int kernel_size);
  torch::Tensor forward(const torch::Tensor& x, Precision precision = Precision::kFloat32);

 private:
  torch::nn::Conv1d conv_{nullptr};
  torch::nn::GroupNorm norm_{nullptr};
};
TORCH_MODULE(Conv1dBlock);

//! Two Conv1d blocks with the (time [+ level]) embedding added after the first, plus a residual.
class ResidualTemporalBlockImpl : public torch::nn::Module {
 public:
  ResidualTemporalBlockImpl(int in_channels, int out_channels, int embed_dim, int kernel_size);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& embedding,
                        Precision precision = Precision::kFloat32);

 private:
  Conv1dBlock block1_{nullptr};
  Conv1dBlock block2_{nullptr};
  torch::nn::Linear embed_{nullptr};
  torch::nn::Conv1d residual_{nullptr};
};
TORCH_MODULE(ResidualTemporalBlock);

//! Diffuser's temporal U-Net: input and output [B, H, transition_dim], diffusion step t [B]
//! (integer), optional plan level [B] (1-based) when num_levels > 0.
class TemporalUNetImpl : public torch::nn::Module {
 public:
  explicit TemporalUNetImpl(const UNetConfig& config);

  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& t,
                        const torch::Tensor& level = {});

  const UNetConfig& config() const { return config_; }
  //! Horizons must be multiples of this (one factor 2 per downsampling).
  int lengthMultiple() const;
  //! Throws std::invalid_argument naming the nearest accepted lengths unless `length` is one.
  void requireLength(int64_t length) const;
  //! Throws std::invalid_argument unless x is [B, H, transition_dim] with an accepted H and, for
  //! a level-conditioned network, level holds one level in [1, num_levels] per sample.
  void checkInput(const torch::Tensor& x, const torch::Tensor& level) const;
  int64_t parameterCount() const;

  //! Precision of the convolutions from the next forward on (training and inference alike).
  void setPrecision(Precision precision) { precision_ = precision; }
  Precision precision() const { return precision_; }

 private:
  UNetConfig config_;
  Precision precision_ = Precision::kFloat32;
  torch::nn::Sequential time_mlp_{nullptr};
  torch::nn::Sequential level_mlp_{nullptr};
  torch::nn::ModuleList downs_;
  torch::nn::ModuleList ups_;
  ResidualTemporalBlock mid1_{nullptr};
  ResidualTemporalBlock mid2_{nullptr};
  Conv1dBlock final_block_{nullptr};
  torch::nn::Conv1d final_conv_{nullptr};
};
TORCH_MODULE(TemporalUNet);

}  // namespace hmd_planner
