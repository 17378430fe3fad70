#include "hmd_planner/guidance/value_function.h"

#include <stdexcept>
#include <string>

namespace hmd_planner {
namespace {

namespace nn = torch::nn;

nn::Conv1d downsample(int channels) {
  return nn::Conv1d(nn::Conv1dOptions(channels, channels, 3).stride(2).padding(1));
}

// One level of the down path: two residual blocks, then the length halves.
struct ValueLevelImpl : nn::Module {
  ValueLevelImpl(int in_channels, int out_channels, int embed_dim, int kernel_size)
      : first(register_module(
            "first", ResidualTemporalBlock(in_channels, out_channels, embed_dim, kernel_size))),
        second(register_module(
            "second", ResidualTemporalBlock(out_channels, out_channels, embed_dim, kernel_size))),
        down(register_module("down", downsample(out_channels))) {}
  ResidualTemporalBlock first;
  ResidualTemporalBlock second;
  nn::Conv1d down;
};
TORCH_MODULE(ValueLevel);

// Length after a stride-2, padding-1, kernel-3 convolution.
int halved(int length) { return (length + 1) / 2; }

}  // namespace

ValueFunctionImpl::ValueFunctionImpl(const ValueConfig& config) : config_(config) {
  const int dim = config.base_dim;
  if (config.transition_dim <= 0 || dim <= 0 || dim % kGroupNormGroups != 0 ||
      config.dim_mults.empty() || config.kernel_size % 2 != 1 || config.horizon < 1) {
    throw std::invalid_argument(
        "value: expected transition_dim > 0, horizon > 0, base_dim a positive multiple of 8, "
        "at least one dim_mult and an odd kernel_size");
  }
  const int mid = dim * config.dim_mults.back();
  if (mid % (4 * kGroupNormGroups) != 0) {
    throw std::invalid_argument(
        "value: base_dim x the last dim_mult must be a multiple of 32 "
        "(the middle blocks narrow it by 2 and 4, GroupNorm(8) each)");
  }
  time_mlp_ = register_module(
      "time_mlp", nn::Sequential(nn::Linear(dim, dim * 4), nn::Mish(), nn::Linear(dim * 4, dim)));
  blocks_ = register_module("blocks", nn::ModuleList());
  int channels = config.transition_dim;
  int length = config.horizon;
  for (int m : config.dim_mults) {
    blocks_->push_back(ValueLevel(channels, dim * m, dim, config.kernel_size));
    channels = dim * m;
    length = halved(length);
  }
  mid1_ = register_module("mid1", ResidualTemporalBlock(mid, mid / 2, dim, config.kernel_size));
  mid_down1_ = register_module("mid_down1", downsample(mid / 2));
  mid2_ = register_module("mid2", ResidualTemporalBlock(mid / 2, mid / 4, dim, config.kernel_size));
  mid_down2_ = register_module("mid_down2", downsample(mid / 4));
  length = halved(halved(length));
  const int features = mid / 4 * length;
  final_ = register_module("final", nn::Sequential(nn::Linear(features + dim, features / 2),
                                                   nn::Mish(), nn::Linear(features / 2, 1)));
}

void ValueFunctionImpl::checkInput(const torch::Tensor& x, const torch::Tensor& t) const {
  if (x.dim() != 3 || x.size(1) != config_.horizon || x.size(2) != config_.transition_dim) {
    throw std::invalid_argument("value: expected input [B, " + std::to_string(config_.horizon) +
                                ", " + std::to_string(config_.transition_dim) + "]");
  }
  if (t.dim() != 1 || t.size(0) != x.size(0)) {
    throw std::invalid_argument("value: expected one diffusion step per sample");
  }
}

torch::Tensor ValueFunctionImpl::forward(const torch::Tensor& x, const torch::Tensor& t) {
  checkInput(x, t);
  // In the window's precision: a float64 copy of the head is the exact reference its lean
  // gradient is tested against.
  const torch::Tensor embedding =
      time_mlp_->forward(sinusoidalStepEmbedding(t, config_.base_dim).to(x.scalar_type()));
  torch::Tensor h = x.transpose(1, 2);
  for (const auto& module : *blocks_) {
    auto level = std::dynamic_pointer_cast<ValueLevelImpl>(module);
    h = level->down(level->second(level->first(h, embedding), embedding));
  }
  h = mid_down1_(mid1_(h, embedding));
  h = mid_down2_(mid2_(h, embedding));
  return final_->forward(torch::cat({h.flatten(1), embedding}, 1)).squeeze(1);
}

}  // namespace hmd_planner
