#include "hmd_planner/diffusion/gaussian_diffusion.h"

#include <ATen/CPUGeneratorImpl.h>

#include <stdexcept>

namespace hmd_planner {
namespace {

torch::Tensor stepTensor(int64_t t, int64_t batch) { return torch::full({batch}, t, torch::kLong); }

// Picks entry t of a [T] buffer for every sample and shapes it to broadcast over [B, H, C].
torch::Tensor extract(const torch::Tensor& buffer, const torch::Tensor& t) {
  return buffer.index_select(0, t).view({-1, 1, 1});
}

}  // namespace

at::Generator makeGenerator(uint64_t seed) { return at::detail::createCPUGenerator(seed); }

GaussianDiffusion::GaussianDiffusion(TemporalUNet model, DiffusionConfig config)
    : model_(std::move(model)), config_(config), schedule_(config.n_steps) {
  if (config.action_dim < 0 || config.action_dim >= model_->config().transition_dim) {
    throw std::invalid_argument("diffusion: action_dim must be in [0, transition_dim)");
  }
}

torch::Tensor GaussianDiffusion::lossWeights(int64_t horizon, int64_t channels) const {
  torch::Tensor w = torch::ones({horizon, channels});
  if (config_.action_dim > 0) {
    w.index_put_({0, torch::indexing::Slice(0, config_.action_dim)}, config_.action_weight);
  }
  return w;
}

torch::Tensor GaussianDiffusion::loss(const torch::Tensor& x0, const Inpainting& condition,
                                      const torch::Tensor& level, at::Generator& generator) {
  const int64_t batch = x0.size(0);
  const torch::Tensor t = torch::randint(config_.n_steps, {batch}, generator, torch::kLong);
  const torch::Tensor noise = torch::randn(x0.sizes(), generator, x0.options());
  const torch::Tensor ac = extract(schedule_.alphas_cumprod, t);
  torch::Tensor x_t = torch::sqrt(ac) * x0 + torch::sqrt(1 - ac) * noise;
  x_t = condition.apply(x_t);
  const torch::Tensor out = model_->forward(x_t, t, level);
  torch::Tensor error = config_.predict_epsilon ? out - noise : condition.apply(out) - x0;
  if (config_.predict_epsilon && condition.mask().defined()) {
    error = error.masked_fill(condition.mask(), 0.0);
  }
  return (error.pow(2) * lossWeights(x0.size(1), x0.size(2))).mean();
}

InferencePath parseInferencePath(const std::string& text, const std::string& where) {
  if (text == "auto") return InferencePath::kAuto;
  if (text == "eager") return InferencePath::kEager;
  if (text == "lean") return InferencePath::kLean;
  throw std::invalid_argument(where + ": expected inference auto, eager or lean, got '" + text +
                              "'");
}

void GaussianDiffusion::setInferencePath(InferencePath path) {
  path_ = path;
  lean_.reset();
  if (path != InferencePath::kEager) lean_ = std::make_shared<const LeanUNet>(*model_);
}

torch::Tensor GaussianDiffusion::denoise(const torch::Tensor& x_t, const torch::Tensor& t,
                                         const torch::Tensor& level) {
  const bool lean =
      path_ == InferencePath::kLean || (path_ == InferencePath::kAuto && x_t.dim() == 3 &&
                                        lean_->fasterThanEager(x_t.size(0), x_t.size(1)));
  if (!lean || torch::GradMode::is_enabled() || model_->precision() != Precision::kFloat32) {
    return model_->forward(x_t, t, level);
  }
  return lean_->forward(x_t, t, level);
}

torch::Tensor GaussianDiffusion::predictStart(const torch::Tensor& x_t, const torch::Tensor& t,
                                              const torch::Tensor& level) {
  torch::Tensor out = denoise(x_t, t, level);
  if (config_.predict_epsilon) {
    const torch::Tensor ac = extract(schedule_.alphas_cumprod, t);
    out = torch::sqrt(1 / ac) * x_t - torch::sqrt(1 / ac - 1) * out;
  }
  return config_.clip_denoised ? out.clamp(-1, 1) : out;
}

int64_t GaussianDiffusion::firstStep(const SampleStart& start) const {
  if (!start.prior.defined()) return config_.n_steps - 1;
  if (start.step < 0 || start.step >= config_.n_steps) {
    throw std::invalid_argument("warm start: step must be in [0, " +
                                std::to_string(config_.n_steps) + "), got " +
                                std::to_string(start.step));
  }
  return start.step;
}

torch::Tensor GaussianDiffusion::initialSample(const Inpainting& condition,
                                               const SampleStart& start, int64_t step,
                                               at::Generator& generator) const {
  const auto sizes = condition.mask().sizes();
  const torch::Tensor noise = torch::randn(sizes, generator, torch::kFloat32);
  if (!start.prior.defined()) return condition.apply(noise);
  if (start.prior.sizes() != sizes) {
    throw std::invalid_argument("warm start: the prior must have the condition's shape");
  }
  const double ac = schedule_.alphas_cumprod[step].item<double>();
  return condition.apply(std::sqrt(ac) * start.prior + std::sqrt(1 - ac) * noise);
}

torch::Tensor GaussianDiffusion::sampleDdpm(const Inpainting& condition, const torch::Tensor& level,
                                            at::Generator& generator, const SampleGuide& guide,
                                            const SampleStart& start) {
  torch::NoGradGuard no_grad;
  const auto sizes = condition.mask().sizes();
  const int64_t first = firstStep(start);
  torch::Tensor x = initialSample(condition, start, first, generator);
  for (int64_t i = first; i >= 0; --i) {
    const torch::Tensor t = stepTensor(i, sizes[0]);
    if (guide) x = condition.apply(guide(x, t, extract(schedule_.posterior_variance, t)));
    const torch::Tensor x0 = predictStart(x, t, level);
    const torch::Tensor mean = extract(schedule_.posterior_mean_coef1, t) * x0 +
                               extract(schedule_.posterior_mean_coef2, t) * x;
    const torch::Tensor z = torch::randn(sizes, generator, torch::kFloat32);
    const double nonzero = i > 0 ? 1.0 : 0.0;
    x = mean + nonzero * torch::exp(0.5 * extract(schedule_.posterior_log_variance_clipped, t)) * z;
    x = condition.apply(x);
  }
  return x;
}

std::vector<int64_t> GaussianDiffusion::ddimTimesteps(int steps, const SampleStart& start) const {
  // From noise: Diffuser's spacing, i * n_steps / steps. From a prior: from its own step down, so
  // the first update denoises exactly the noise the prior was given.
  const int64_t span = start.prior.defined() ? firstStep(start) + 1 : config_.n_steps;
  if (steps < 1 || steps > span) {
    throw std::invalid_argument("ddim: steps must be in [1, " + std::to_string(span) + "], got " +
                                std::to_string(steps));
  }
  std::vector<int64_t> out;
  out.reserve(static_cast<size_t>(steps));
  for (int i = 0; i < steps; ++i) {
    out.push_back(start.prior.defined() ? span - 1 - i * span / steps
                                        : static_cast<int64_t>(steps - 1 - i) * span / steps);
  }
  return out;
}

torch::Tensor GaussianDiffusion::sampleDdim(const Inpainting& condition, const torch::Tensor& level,
                                            int steps, double eta, at::Generator& generator,
                                            const SampleGuide& guide, const SampleStart& start) {
  torch::NoGradGuard no_grad;
  const std::vector<int64_t> times = ddimTimesteps(steps, start);
  const auto sizes = condition.mask().sizes();
  torch::Tensor x = initialSample(condition, start, times.front(), generator);
  const auto ac_all = schedule_.alphas_cumprod.accessor<float, 1>();
  for (size_t k = 0; k < times.size(); ++k) {
    const int64_t step = times[k];
    const double ac = ac_all[step];
    const double ac_prev = k + 1 < times.size() ? ac_all[times[k + 1]] : 1.0;
    const torch::Tensor t = stepTensor(step, sizes[0]);
    if (guide) x = condition.apply(guide(x, t, extract(schedule_.posterior_variance, t)));
    const torch::Tensor x0 = predictStart(x, t, level);
    const torch::Tensor eps = (x - std::sqrt(ac) * x0) / std::sqrt(1 - ac);
    const double sigma =
        eta * std::sqrt((1 - ac_prev) / (1 - ac)) * std::sqrt(std::max(0.0, 1 - ac / ac_prev));
    const torch::Tensor z = torch::randn(sizes, generator, torch::kFloat32);
    x = std::sqrt(ac_prev) * x0 + std::sqrt(std::max(0.0, 1 - ac_prev - sigma * sigma)) * eps +
        sigma * z;
    x = condition.apply(x);
  }
  return x;
}

}  // namespace hmd_planner
