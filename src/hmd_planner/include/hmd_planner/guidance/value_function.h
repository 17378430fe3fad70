#pragma once

#include <torch/torch.h>

#include <vector>

#include "hmd_planner/diffusion/temporal_unet.h"

namespace hmd_planner {

//! Shape of Diffuser's value function: the temporal U-Net's down path over a noised window
//! (every level halves the length), two narrowing middle blocks that halve it twice more, and
//! an MLP on the flattened features with the step's time embedding.
struct ValueConfig {
  int transition_dim = 14;  //!< channels of one time step (actions first, then obs)
  int horizon = 32;         //!< window length the MLP's input size is built for
  //! Steps between the window's states in the data: 1 for Diffuser's dense windows, the level's
  //! stride for the jumpy top-level windows of HD and HM-Diffuser.
  int stride = 1;
  //! Whether each step holds the action before the observation (Diffuser) or the observation
  //! only (the state plans of HD and HM-Diffuser).
  bool include_actions = true;
  int base_dim = 32;  //!< channels of the first level; also the time embedding
  std::vector<int> dim_mults{1, 2, 4, 8};
  int kernel_size = 5;
};

//! V(x_t, t): input [B, horizon, transition_dim] and integer steps [B], output [B] in the
//! normalised units the training objective chose (ValueModel undoes them).
class ValueFunctionImpl : public torch::nn::Module {
 public:
  explicit ValueFunctionImpl(const ValueConfig& config);

  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& t);
  //! Throws std::invalid_argument for what forward refuses (the lean gradient shares it).
  void checkInput(const torch::Tensor& x, const torch::Tensor& t) const;
  const ValueConfig& config() const { return config_; }

 private:
  ValueConfig config_;
  torch::nn::Sequential time_mlp_{nullptr};
  torch::nn::ModuleList blocks_;  // per level: two residual blocks, then a stride-2 conv
  ResidualTemporalBlock mid1_{nullptr};
  torch::nn::Conv1d mid_down1_{nullptr};
  ResidualTemporalBlock mid2_{nullptr};
  torch::nn::Conv1d mid_down2_{nullptr};
  torch::nn::Sequential final_{nullptr};
};
TORCH_MODULE(ValueFunction);

}  // namespace hmd_planner
