#include "hmd_planner/diffusion/mlp_heads.h"

#include <stdexcept>

namespace hmd_planner {

MlpImpl::MlpImpl(const MlpConfig& config) : config_(config) {
  if (config.input_dim <= 0 || config.output_dim <= 0) {
    throw std::invalid_argument("mlp: input_dim and output_dim must be positive");
  }
  layers_ = register_module("layers", torch::nn::Sequential());
  int width = config.input_dim;
  for (int hidden : config.hidden) {
    if (hidden <= 0) throw std::invalid_argument("mlp: hidden widths must be positive");
    layers_->push_back(torch::nn::Linear(width, hidden));
    layers_->push_back(torch::nn::ReLU());
    width = hidden;
  }
  layers_->push_back(torch::nn::Linear(width, config.output_dim));
}

torch::Tensor MlpImpl::forward(const torch::Tensor& x) {
  if (x.size(-1) != config_.input_dim) {
    throw std::invalid_argument("mlp: expected inputs of width " +
                                std::to_string(config_.input_dim) + ", got " +
                                std::to_string(x.size(-1)));
  }
  if (precision_ == Precision::kFloat32) return layers_->forward(x);
  torch::Tensor h = x;
  for (const auto& layer : layers_->children()) {
    if (auto* linear = layer->as<torch::nn::LinearImpl>()) {
      h = applyLinear(*linear, h, precision_);
    } else {
      h = torch::relu(h);
    }
  }
  return h;
}

}  // namespace hmd_planner
