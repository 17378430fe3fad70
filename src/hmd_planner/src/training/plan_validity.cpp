#include "hmd_planner/training/plan_validity.h"

#include <stdexcept>

namespace hmd_planner {

void PlanValidityConfig::validate() const {
  layout.validate();
  if (pairs < 1) throw std::invalid_argument("validity.pairs: expected >= 1");
  if (steps < 1) throw std::invalid_argument("validity.steps: expected >= 1");
}

PlanValidityProbe::PlanValidityProbe(std::shared_ptr<const hmd_sim::SceneAdapter> scene,
                                     PlanValidityConfig config, ModelHeader header,
                                     DiffusionConfig diffusion)
    : scene_(std::move(scene)),
      config_(std::move(config)),
      header_(std::move(header)),
      diffusion_(diffusion) {
  config_.validate();
  for (int i = 0; i < config_.pairs; ++i) {
    pairs_.push_back(scene_->evaluationEpisode("multi", config_.seed + static_cast<uint64_t>(i)));
  }
}

double PlanValidityProbe::measure(const std::shared_ptr<torch::nn::Module>& network) const {
  auto unet = std::dynamic_pointer_cast<TemporalUNetImpl>(network);
  if (!unet) throw std::invalid_argument("plan validity: the network is not a temporal U-Net");
  DiffusionModel model;
  model.header = header_;
  model.levels = {{1, WindowSpec{config_.layout.window, 1, false}, {}}};
  model.diffusion = std::make_unique<GaussianDiffusion>(TemporalUNet(unet), diffusion_);
  model.diffusion->setInferencePath(InferencePath::kAuto);  // this checkpoint's weights
  RecursivePlanner planner(scene_, std::move(model), std::nullopt, std::nullopt, config_.layout,
                           SamplerSettings{"ddim", config_.steps, 0.0}, 1);
  int valid = 0;
  for (size_t i = 0; i < pairs_.size(); ++i) {
    PlanRequest request;
    request.start = pairs_[i].start;
    request.goal = pairs_[i].goal;
    request.level = config_.layout.levels();
    request.seed = config_.seed + i;
    if (planner.plan(request).feasibility >= 1.0) ++valid;
  }
  return static_cast<double>(valid) / config_.pairs;
}

}  // namespace hmd_planner
