#pragma once

#include <ATen/core/Generator.h>
#include <torch/torch.h>

#include <functional>
#include <memory>
#include <string>

#include "hmd_planner/diffusion/diffusion_schedule.h"
#include "hmd_planner/diffusion/inpainting.h"
#include "hmd_planner/diffusion/lean_unet.h"
#include "hmd_planner/diffusion/temporal_unet.h"

namespace hmd_planner {

struct DiffusionConfig {
  int n_steps = 256;
  bool predict_epsilon = false;  //!< Diffuser predicts x0 (false) in Maze2D and locomotion
  bool clip_denoised = true;     //!< clamp the predicted x0 to [-1, 1] (limits normalizer)
  int action_dim = 0;            //!< columns [0, action_dim) hold actions
  double action_weight = 1.0;    //!< loss weight of the first action (Diffuser: 1 maze, 10 loco)
};

//! A seeded CPU generator: same seed, same samples.
at::Generator makeGenerator(uint64_t seed);

//! Where guidance enters the samplers (Diffuser's value-guided n_step_guided_p_sample; the
//! locomotion planning issue supplies the value head): called at every denoising step before the
//! model's prediction with x_t, the step index t ([B]) and DDPM's posterior variance at t
//! ([B, 1, 1]); returns the moved x_t, on which the sampler re-applies the conditioning. The
//! samplers run without gradients; a guide enables them inside itself (torch::AutoGradMode)
//! around its value head only.
using SampleGuide = std::function<torch::Tensor(const torch::Tensor& x_t, const torch::Tensor& t,
                                                const torch::Tensor& posterior_variance)>;

//! Where a sampler starts. By default from pure noise at the last step; with a `prior` x0
//! ([B, H, C], normalised, the condition's shape) from that prior noised to `step` by the
//! forward process, q(x_step | x0), and denoised from there down: a warm start, which spends its
//! denoising steps on [0, step] only.
struct SampleStart {
  torch::Tensor prior;
  int64_t step = -1;  //!< in [0, n_steps); ignored without a prior
};

//! Which U-Net forward the samplers call. kAuto: the lean path (lean_unet.h) for the inputs
//! where it measured faster than LibTorch (LeanUNet::fasterThanEager), LibTorch for the rest;
//! kEager and kLean force one. Training, gradients and bf16 networks always take LibTorch's.
enum class InferencePath { kAuto, kEager, kLean };
//! "auto", "eager" or "lean"; throws std::invalid_argument naming `where` otherwise.
InferencePath parseInferencePath(const std::string& text, const std::string& where);

//! Diffuser's Gaussian diffusion over trajectories [B, H, C] with inpainting conditioning, the
//! DDPM ancestral sampler and a DDIM sampler with any number of steps.
class GaussianDiffusion {
 public:
  GaussianDiffusion(TemporalUNet model, DiffusionConfig config);

  const DiffusionConfig& config() const { return config_; }
  const DiffusionSchedule& schedule() const { return schedule_; }
  TemporalUNet& model() { return model_; }

  //! The samplers' forward (default kEager: a training objective's weights keep changing).
  //! kAuto and kLean copy the weights into the lean path here: set it again after changing
  //! them.
  void setInferencePath(InferencePath path);
  InferencePath inferencePath() const { return path_; }

  //! Weighted L2 loss at uniformly drawn steps; conditioned entries contribute no error.
  torch::Tensor loss(const torch::Tensor& x0, const Inpainting& condition,
                     const torch::Tensor& level, at::Generator& generator);

  //! The model's estimate of x0 from x_t (clipped when clip_denoised).
  torch::Tensor predictStart(const torch::Tensor& x_t, const torch::Tensor& t,
                             const torch::Tensor& level);

  //! Ancestral sampling over every step from the start's (all n_steps from noise), as Diffuser.
  //! The shape comes from the condition. Throws std::invalid_argument for a prior of another
  //! shape or a start step out of range.
  torch::Tensor sampleDdpm(const Inpainting& condition, const torch::Tensor& level,
                           at::Generator& generator, const SampleGuide& guide = {},
                           const SampleStart& start = {});
  //! DDIM over the `steps` steps ddimTimesteps(steps, start) visits; eta = 0 deterministic,
  //! eta = 1 draws DDPM's posterior variance.
  torch::Tensor sampleDdim(const Inpainting& condition, const torch::Tensor& level, int steps,
                           double eta, at::Generator& generator, const SampleGuide& guide = {},
                           const SampleStart& start = {});

  //! The step indices DDIM visits, highest first: from noise, i * n_steps / steps for
  //! i = steps - 1 .. 0; from a prior noised to step s, s - i * (s + 1) / steps for
  //! i = 0 .. steps - 1. Throws std::invalid_argument unless 1 <= steps <= n_steps (s + 1).
  std::vector<int64_t> ddimTimesteps(int steps, const SampleStart& start = {}) const;

 private:
  torch::Tensor lossWeights(int64_t horizon, int64_t channels) const;
  torch::Tensor denoise(const torch::Tensor& x_t, const torch::Tensor& t,
                        const torch::Tensor& level);
  //! x at the sampler's first step: the condition applied to noise, or to the prior noised to
  //! `step` (the first step visited).
  torch::Tensor initialSample(const Inpainting& condition, const SampleStart& start, int64_t step,
                              at::Generator& generator) const;
  //! The step a sampler starts at: the start's with a prior, else n_steps - 1.
  int64_t firstStep(const SampleStart& start) const;

  TemporalUNet model_;
  InferencePath path_ = InferencePath::kEager;
  std::shared_ptr<const LeanUNet> lean_;  // the weights' copy for kAuto and kLean
  DiffusionConfig config_;
  DiffusionSchedule schedule_;
};

}  // namespace hmd_planner
