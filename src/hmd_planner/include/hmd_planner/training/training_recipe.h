#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hmd_planner/training/plan_validity.h"
#include "hmd_planner/training/trainer.h"
#include "hmd_planner/training/training_objective.h"

namespace hmd_planner {

//! A training config file (`hmd_train --config FILE.yaml`): what to train, on which bags, into
//! which model directory. See config/*.yaml for examples.
struct TrainingRecipe {
  std::string kind;  //!< diffusion, inverse_dynamics, reward, depth or value
  std::string out;
  std::vector<std::string> datasets;
  Normalizer::Kind normalizer = Normalizer::Kind::kLimits;
  //! `trajectories: joined` trains on runs of legs that continue one another (joinContinuous);
  //! `as_recorded` (the default) on the bags' trajectories as they are.
  bool join_trajectories = false;
  YAML::Node network;
  TrainerConfig trainer;
  //! `validity:` (HM-Diffuser recipes): plan validity of the EMA network at every checkpoint,
  //! fields strides, top_intervals, window (the planner's layout), pairs, seed, steps.
  std::optional<PlanValidityConfig> validity;
};

//! Throws ModelError naming the file and field at fault. Paths inside are used as written
//! (relative ones from the caller's working directory).
TrainingRecipe loadTrainingRecipe(const std::string& path);

//! The objective a recipe describes, on a dataset already loaded with the recipe's normaliser.
std::unique_ptr<TrainingObjective> makeObjective(const TrainingRecipe& recipe,
                                                 const TrajectoryDataset& dataset,
                                                 const std::string& where);

}  // namespace hmd_planner
