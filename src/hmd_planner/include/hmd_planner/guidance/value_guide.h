#pragma once

#include "hmd_planner/diffusion/gaussian_diffusion.h"
#include "hmd_planner/diffusion/inpainting.h"
#include "hmd_planner/planning/trained_models.h"

namespace hmd_planner {

//! Diffuser's value guidance (n_step_guided_p_sample), its locomotion defaults.
struct GuideSettings {
  double scale = 0.1;             //!< x_t += scale * grad
  int n_guide_steps = 2;          //!< gradient steps per denoising step
  int t_stopgrad = 2;             //!< no guidance below this diffusion step
  bool scale_grad_by_std = true;  //!< multiply the gradient by the posterior variance at t
  //! Throws std::invalid_argument naming the field unless scale >= 0, n_guide_steps >= 0 and
  //! t_stopgrad >= 0.
  void validate() const;
};

//! A SampleGuide that, at every denoising step, n_guide_steps times moves x_t along the value's
//! gradient (scaled by the posterior variance when set, zero for t < t_stopgrad) and re-applies
//! `condition`; gradients are on only around the value head. The value must have been trained
//! on the sampler's schedule (n_steps) and window (horizon, channels): checked per call, with
//! std::invalid_argument naming what differs.
SampleGuide makeValueGuide(const ValueModel& value, const GuideSettings& settings,
                           Inpainting condition);

}  // namespace hmd_planner
