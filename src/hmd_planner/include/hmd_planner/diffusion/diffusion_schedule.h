#pragma once

#include <torch/torch.h>

namespace hmd_planner {

//! Diffuser's cosine schedule (s = 0.008) and every buffer its samplers read. Computed in
//! double precision, stored as float32 [T].
struct DiffusionSchedule {
  explicit DiffusionSchedule(int steps);

  int steps;
  torch::Tensor betas;
  torch::Tensor alphas_cumprod;
  torch::Tensor alphas_cumprod_prev;
  torch::Tensor posterior_variance;
  torch::Tensor posterior_log_variance_clipped;
  torch::Tensor posterior_mean_coef1;
  torch::Tensor posterior_mean_coef2;

  //! The betas of the formula, in double precision, for tests and documentation.
  static torch::Tensor cosineBetas(int steps, double s = 0.008);
};

}  // namespace hmd_planner
