#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hmd_planner/evaluation/evaluation.h"
#include "hmd_planner/planning/recursive_planner.h"
#include "hmd_sim/scene_adapter.h"

namespace hmd_planner {

//! How a training run measures plan validity: `pairs` held-out start-goal pairs (Multi2D
//! episodes from `seed` on, both ends in random free cells, unlike the training windows which
//! follow expert routes), each planned from the top level of `layout` with DDIM `steps`.
struct PlanValidityConfig {
  LevelLayout layout;
  int pairs = 32;
  uint64_t seed = 1000000;
  int steps = 10;

  //! Throws std::invalid_argument naming the field unless pairs, steps and the layout are valid.
  void validate() const;
};

//! Share of sampled plans whose every dense step stays in free space, for a level-conditioned
//! U-Net while it trains (the trainer's EMA network, sampled in place without copying it).
class PlanValidityProbe {
 public:
  PlanValidityProbe(std::shared_ptr<const hmd_sim::SceneAdapter> scene, PlanValidityConfig config,
                    ModelHeader header, DiffusionConfig diffusion);

  //! `network` must be a TemporalUNet conditioned on as many levels as the layout has.
  double measure(const std::shared_ptr<torch::nn::Module>& network) const;
  const PlanValidityConfig& config() const { return config_; }

 private:
  std::shared_ptr<const hmd_sim::SceneAdapter> scene_;
  PlanValidityConfig config_;
  ModelHeader header_;
  DiffusionConfig diffusion_;
  std::vector<EpisodeSetup> pairs_;  //!< fixed for the whole run, drawn once
};

}  // namespace hmd_planner
