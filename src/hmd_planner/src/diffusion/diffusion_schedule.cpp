#include "hmd_planner/diffusion/diffusion_schedule.h"

#include <cmath>
#include <stdexcept>

namespace hmd_planner {

torch::Tensor DiffusionSchedule::cosineBetas(int steps, double s) {
  // x runs over 0..T inclusive with T+1 points and is divided by T+1, exactly as Diffuser does.
  const int n = steps + 1;
  const torch::Tensor x = torch::linspace(0, n, n, torch::kFloat64);
  torch::Tensor ac = torch::cos(((x / n) + s) / (1 + s) * M_PI * 0.5).pow(2);
  ac = ac / ac[0];
  const torch::Tensor betas = 1 - (ac.slice(0, 1) / ac.slice(0, 0, steps));
  return betas.clamp(0, 0.999);
}

DiffusionSchedule::DiffusionSchedule(int steps_in) : steps(steps_in) {
  if (steps < 1) throw std::invalid_argument("diffusion: n_steps must be at least 1");
  const torch::Tensor b = cosineBetas(steps);
  const torch::Tensor a = 1 - b;
  const torch::Tensor ac = torch::cumprod(a, 0);
  const torch::Tensor ac_prev = torch::cat({torch::ones({1}, torch::kFloat64), ac.slice(0, 0, -1)});
  const torch::Tensor var = b * (1 - ac_prev) / (1 - ac);
  betas = b.to(torch::kFloat32);
  alphas_cumprod = ac.to(torch::kFloat32);
  alphas_cumprod_prev = ac_prev.to(torch::kFloat32);
  posterior_variance = var.to(torch::kFloat32);
  posterior_log_variance_clipped = torch::log(var.clamp_min(1e-20)).to(torch::kFloat32);
  posterior_mean_coef1 = (b * torch::sqrt(ac_prev) / (1 - ac)).to(torch::kFloat32);
  posterior_mean_coef2 = ((1 - ac_prev) * torch::sqrt(a) / (1 - ac)).to(torch::kFloat32);
}

}  // namespace hmd_planner
