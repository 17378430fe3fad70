#include "hmd_planner/guidance/value_guide.h"

#include <stdexcept>
#include <string>

namespace hmd_planner {

void GuideSettings::validate() const {
  if (!(scale >= 0.0)) throw std::invalid_argument("guide: field 'scale' must be >= 0");
  if (n_guide_steps < 0) throw std::invalid_argument("guide: field 'n_guide_steps' must be >= 0");
  if (t_stopgrad < 0) throw std::invalid_argument("guide: field 't_stopgrad' must be >= 0");
}

SampleGuide makeValueGuide(const ValueModel& value, const GuideSettings& settings,
                           Inpainting condition) {
  settings.validate();
  return [value, settings, condition = std::move(condition)](
             const torch::Tensor& x_t, const torch::Tensor& t,
             const torch::Tensor& posterior_variance) {
    const ValueConfig& config = value.value->config();
    if (x_t.dim() != 3 || x_t.size(1) != config.horizon || x_t.size(2) != config.transition_dim) {
      throw std::invalid_argument(
          "guide: the value head scores windows of " + std::to_string(config.horizon) + " x " +
          std::to_string(config.transition_dim) + ", the sampler draws " +
          std::to_string(x_t.size(1)) + " x " + std::to_string(x_t.size(2)));
    }
    if (t.max().item<int64_t>() >= value.n_steps) {
      throw std::invalid_argument(
          "guide: the value head was trained on " + std::to_string(value.n_steps) +
          " diffusion steps, the sampler is at step " + std::to_string(t.max().item<int64_t>()));
    }
    // Rows below t_stopgrad keep x_t as it is.
    const torch::Tensor active = (t >= settings.t_stopgrad).to(torch::kFloat32).view({-1, 1, 1});
    if (settings.n_guide_steps == 0 || settings.scale == 0.0 || active.sum().item<float>() == 0) {
      return x_t;
    }
    torch::Tensor x = x_t;
    for (int step = 0; step < settings.n_guide_steps; ++step) {
      torch::Tensor grad = value.gradient(x, t);
      if (settings.scale_grad_by_std) grad = grad * posterior_variance;
      x = condition.apply(x + settings.scale * grad * active);
    }
    return x;
  };
}

}  // namespace hmd_planner
