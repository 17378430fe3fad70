#include "hmd_planner/diffusion/temporal_unet.h"

#include <cmath>
#include <stdexcept>

#include "hmd_planner/diffusion/training_mish.h"

namespace hmd_planner {
namespace {

namespace nn = torch::nn;

// One resolution level of the down path (two residual blocks, then an optional stride-2 conv)
// or of the up path (two residual blocks, then a transposed conv).
struct PathLevelImpl : nn::Module {
  PathLevelImpl(int in_channels, int out_channels, int embed_dim, int kernel_size, bool resample,
                bool up)
      : first(register_module(
            "first", ResidualTemporalBlock(in_channels, out_channels, embed_dim, kernel_size))),
        second(register_module(
            "second", ResidualTemporalBlock(out_channels, out_channels, embed_dim, kernel_size))) {
    if (resample && !up) {
      down = register_module(
          "down",
          nn::Conv1d(nn::Conv1dOptions(out_channels, out_channels, 3).stride(2).padding(1)));
    }
    if (resample && up) {
      upsample = register_module(
          "up",
          nn::ConvTranspose1d(
              nn::ConvTranspose1dOptions(out_channels, out_channels, 4).stride(2).padding(1)));
    }
  }
  ResidualTemporalBlock first;
  ResidualTemporalBlock second;
  nn::Conv1d down{nullptr};
  nn::ConvTranspose1d upsample{nullptr};
};
TORCH_MODULE(PathLevel);

}  // namespace

torch::Tensor sinusoidalStepEmbedding(const torch::Tensor& t, int dim) {
  // freq_i = exp(-i ln(1e4) / (half - 1)).
  const int half = dim / 2;
  const double scale = std::log(10000.0) / (half - 1);
  const torch::Tensor freqs = torch::exp(torch::arange(half, torch::kFloat32) * -scale);
  const torch::Tensor args = t.to(torch::kFloat32).unsqueeze(1) * freqs.unsqueeze(0);
  return torch::cat({torch::sin(args), torch::cos(args)}, 1);
}

Conv1dBlockImpl::Conv1dBlockImpl(int in_channels, int out_channels, int kernel_size)
    : conv_(register_module(
          "conv",
          nn::Conv1d(
              nn::Conv1dOptions(in_channels, out_channels, kernel_size).padding(kernel_size / 2)))),
      norm_(register_module("norm",
                            nn::GroupNorm(nn::GroupNormOptions(kGroupNormGroups, out_channels)))) {}

torch::Tensor Conv1dBlockImpl::forward(const torch::Tensor& x, Precision precision) {
  const torch::Tensor normed = norm_(applyConv1d(*conv_, x, precision));
  // A training forward (train mode, recording gradients) takes the one-exponential Mish:
  // LibTorch's is a third of a step at these widths. Every other forward keeps LibTorch's, the
  // bits the committed rows and PTE rounds were made with where they run this forward rather
  // than the lean one.
  const bool training_step = is_training() && torch::GradMode::is_enabled();
  return training_step ? trainingMish(normed) : torch::mish(normed);
}

ResidualTemporalBlockImpl::ResidualTemporalBlockImpl(int in_channels, int out_channels,
                                                     int embed_dim, int kernel_size)
    : block1_(register_module("block1", Conv1dBlock(in_channels, out_channels, kernel_size))),
      block2_(register_module("block2", Conv1dBlock(out_channels, out_channels, kernel_size))),
      embed_(register_module("embed", nn::Linear(embed_dim, out_channels))) {
  if (in_channels != out_channels) {
    residual_ =
        register_module("residual", nn::Conv1d(nn::Conv1dOptions(in_channels, out_channels, 1)));
  }
}

torch::Tensor ResidualTemporalBlockImpl::forward(const torch::Tensor& x,
                                                 const torch::Tensor& embedding,
                                                 Precision precision) {
  // The embedding's linear layer stays float32: [B, embed] x [embed, C] is too small to gain.
  torch::Tensor out = block1_(x, precision) + embed_(torch::mish(embedding)).unsqueeze(-1);
  out = block2_(out, precision);
  return out + (residual_ ? applyConv1d(*residual_, x, precision) : x);
}

TemporalUNetImpl::TemporalUNetImpl(const UNetConfig& config) : config_(config) {
  if (config.transition_dim <= 0 || config.base_dim <= 0 ||
      config.base_dim % kGroupNormGroups != 0 || config.dim_mults.empty() ||
      config.kernel_size % 2 != 1) {
    throw std::invalid_argument(
        "unet: expected transition_dim > 0, base_dim a positive multiple of 8 (GroupNorm(8)), "
        "at least one dim_mult and an odd kernel_size");
  }
  const int dim = config.base_dim;
  time_mlp_ = register_module(
      "time_mlp", nn::Sequential(nn::Linear(dim, dim * 4), nn::Mish(), nn::Linear(dim * 4, dim)));
  if (config.num_levels > 0) {
    level_mlp_ = register_module("level_mlp", nn::Sequential(nn::Linear(config.num_levels, dim * 4),
                                                             nn::Mish(), nn::Linear(dim * 4, dim)));
  }
  std::vector<int> dims{config.transition_dim};
  for (int m : config.dim_mults) dims.push_back(dim * m);
  const size_t levels = config.dim_mults.size();
  downs_ = register_module("downs", nn::ModuleList());
  for (size_t i = 0; i < levels; ++i) {
    downs_->push_back(
        PathLevel(dims[i], dims[i + 1], dim, config.kernel_size, i + 1 < levels, false));
  }
  const int mid = dims.back();
  mid1_ = register_module("mid1", ResidualTemporalBlock(mid, mid, dim, config.kernel_size));
  mid2_ = register_module("mid2", ResidualTemporalBlock(mid, mid, dim, config.kernel_size));
  ups_ = register_module("ups", nn::ModuleList());
  for (size_t i = levels - 1; i >= 1; --i) {
    // Skip connections double the input channels; every up level upsamples, as in Diffuser.
    ups_->push_back(PathLevel(dims[i + 1] * 2, dims[i], dim, config.kernel_size, true, true));
  }
  final_block_ = register_module("final_block", Conv1dBlock(dim, dim, config.kernel_size));
  final_conv_ =
      register_module("final_conv", nn::Conv1d(nn::Conv1dOptions(dim, config.transition_dim, 1)));
}

int TemporalUNetImpl::lengthMultiple() const {
  return 1 << (static_cast<int>(config_.dim_mults.size()) - 1);
}

void TemporalUNetImpl::requireLength(int64_t length) const {
  const int64_t m = lengthMultiple();
  if (length > 0 && length % m == 0) return;
  const int64_t below = std::max<int64_t>(m, length / m * m);
  throw std::invalid_argument("unet: sequence length " + std::to_string(length) +
                              " is not accepted; lengths must be positive multiples of " +
                              std::to_string(m) + " (nearest: " + std::to_string(below) + " or " +
                              std::to_string(below + m) + ")");
}

int64_t TemporalUNetImpl::parameterCount() const {
  int64_t count = 0;
  for (const auto& p : parameters()) count += p.numel();
  return count;
}

void TemporalUNetImpl::checkInput(const torch::Tensor& x, const torch::Tensor& level) const {
  if (x.dim() != 3 || x.size(2) != config_.transition_dim) {
    throw std::invalid_argument("unet: expected input [B, H, " +
                                std::to_string(config_.transition_dim) + "], got " +
                                std::to_string(x.dim()) + "-d input");
  }
  requireLength(x.size(1));
  if (config_.num_levels == 0) return;
  if (!level.defined() || level.numel() != x.size(0)) {
    throw std::invalid_argument("unet: a level-conditioned model needs one level per sample");
  }
  const torch::Tensor index = level.to(torch::kLong);
  if (index.min().item<int64_t>() < 1 || index.max().item<int64_t>() > config_.num_levels) {
    throw std::invalid_argument("unet: level out of range [1, " +
                                std::to_string(config_.num_levels) + "]");
  }
}

torch::Tensor TemporalUNetImpl::forward(const torch::Tensor& x, const torch::Tensor& t,
                                        const torch::Tensor& level) {
  checkInput(x, level);
  torch::Tensor embedding = time_mlp_->forward(sinusoidalStepEmbedding(t, config_.base_dim));
  if (level_mlp_) {
    const torch::Tensor index = level.to(torch::kLong) - 1;
    embedding = embedding +
                level_mlp_->forward(torch::one_hot(index, config_.num_levels).to(torch::kFloat32));
  }
  torch::Tensor h = x.transpose(1, 2);
  std::vector<torch::Tensor> skips;
  for (const auto& module : *downs_) {
    auto level_module = std::dynamic_pointer_cast<PathLevelImpl>(module);
    h = level_module->first(h, embedding, precision_);
    h = level_module->second(h, embedding, precision_);
    skips.push_back(h);
    if (level_module->down) h = applyConv1d(*level_module->down, h, precision_);
  }
  h = mid2_(mid1_(h, embedding, precision_), embedding, precision_);
  for (const auto& module : *ups_) {
    auto level_module = std::dynamic_pointer_cast<PathLevelImpl>(module);
    h = torch::cat({h, skips.back()}, 1);
    skips.pop_back();
    h = level_module->first(h, embedding, precision_);
    h = level_module->second(h, embedding, precision_);
    h = applyConvTranspose1d(*level_module->upsample, h, precision_);
  }
  return applyConv1d(*final_conv_, final_block_(h, precision_), precision_).transpose(1, 2);
}

}  // namespace hmd_planner
