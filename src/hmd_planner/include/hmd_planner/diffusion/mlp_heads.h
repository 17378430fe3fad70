#pragma once

#include <torch/torch.h>

#include <vector>

#include "hmd_planner/diffusion/precision.h"

namespace hmd_planner {

//! Linear layers with ReLU between them: input -> hidden... -> output.
struct MlpConfig {
  int input_dim = 0;
  std::vector<int> hidden{256, 256};
  int output_dim = 0;
};

class MlpImpl : public torch::nn::Module {
 public:
  explicit MlpImpl(const MlpConfig& config);
  torch::Tensor forward(const torch::Tensor& x);
  const MlpConfig& config() const { return config_; }
  //! Precision of the linear layers from the next forward on.
  void setPrecision(Precision precision) { precision_ = precision; }

 private:
  MlpConfig config_;
  Precision precision_ = Precision::kFloat32;
  torch::nn::Sequential layers_{nullptr};
};
TORCH_MODULE(Mlp);

//! Inverse dynamics (s_t, s_t+1) -> a_t, the Decision-Diffuser head: 2 hidden layers of 256.
inline MlpConfig inverseDynamicsConfig(int obs_dim, int action_dim) {
  return {2 * obs_dim, {256, 256}, action_dim};
}
//! Reward model (s_t, a_t) -> r_t.
inline MlpConfig rewardConfig(int obs_dim, int action_dim) {
  return {obs_dim + action_dim, {256, 256}, 1};
}
//! Adaptive Plan Pondering's depth predictor (s_0, s_g) -> logits over levels: 3 layers, 256
//! units, ReLU.
inline MlpConfig depthPredictorConfig(int goal_dim, int levels) {
  return {2 * goal_dim, {256, 256}, levels};
}

}  // namespace hmd_planner
