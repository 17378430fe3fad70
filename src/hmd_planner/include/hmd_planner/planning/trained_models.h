#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "hmd_planner/diffusion/gaussian_diffusion.h"
#include "hmd_planner/diffusion/mlp_heads.h"
#include "hmd_planner/diffusion/normalizer.h"
#include "hmd_planner/guidance/lean_value_gradient.h"
#include "hmd_planner/guidance/value_function.h"
#include "hmd_planner/training/training_objective.h"
#include "hmd_planner/training/value_objective.h"

namespace hmd_planner {

//! Fields every model directory's config.yaml carries.
struct ModelHeader {
  std::string dir;
  std::string kind;
  std::string scene;
  int obs_dim = 0;
  int action_dim = 0;
  Normalizer normalizer;
};

//! A trained diffusion model directory, ready to sample (EMA weights, eval mode).
struct DiffusionModel {
  ModelHeader header;
  ConditionMode condition = ConditionMode::kStartGoal;
  std::vector<LevelWindow> levels;
  std::unique_ptr<GaussianDiffusion> diffusion;
};

//! A trained MLP head directory (inverse dynamics or reward).
struct HeadModel {
  ModelHeader header;
  Mlp mlp{nullptr};
};

//! A trained value head directory: V(x_t, t) in the data's return units.
struct ValueModel {
  ModelHeader header;
  ValueFunction value{nullptr};
  int n_steps = 20;  //!< the diffusion schedule it was trained on (a guided model's must match)
  ValueTargetConfig targets;  //!< what its values are returns of
  double target_mean = 0.0;
  double target_std = 1.0;

  //! The hand-written gradient, loaded unless the inference path is eager.
  std::shared_ptr<const LeanValueGradient> lean;
  InferencePath inference = InferencePath::kAuto;

  //! Discounted returns-to-go of normalised windows x_t [B, horizon, Da + Do] at steps t [B];
  //! differentiable in x_t.
  torch::Tensor operator()(const torch::Tensor& x_t, const torch::Tensor& t) const;
  //! d operator()(x_b, t_b) / d x_b for every window, [B, horizon, Da + Do]: by the lean path
  //! where `inference` is lean, or auto and lean is faster for B windows; by autograd (outside
  //! inference mode, which the samplers run in) otherwise.
  torch::Tensor gradient(const torch::Tensor& x_t, const torch::Tensor& t) const;
};

//! Loads `<dir>/config.yaml` and its weights; every missing, mistyped or inconsistent field and
//! every missing or mismatched weight file throws ModelError naming the file and the field.
//! The model's samplers use `inference` (weights are fixed once loaded, so auto by default).
DiffusionModel loadDiffusionModel(const std::string& dir,
                                  InferencePath inference = InferencePath::kAuto);
HeadModel loadHeadModel(const std::string& dir, const std::string& expected_kind);
ValueModel loadValueModel(const std::string& dir, InferencePath inference = InferencePath::kAuto);

//! Rows of an Eigen matrix as a float tensor [rows, cols].
torch::Tensor rowsAsTensor(const Eigen::MatrixXd& rows);

//! The inverse-dynamics head's action from each row of `from` to the same row of `to`
//! (unnormalised states, [N, obs_dim] each; unnormalised actions [N, action_dim]); runs without
//! gradients.
Eigen::MatrixXd inferActions(const HeadModel& head, const Eigen::MatrixXd& from,
                             const Eigen::MatrixXd& to);
//! The reward head's r(s_t, a_t) for each row of `states` [N, obs_dim] and `actions`
//! [N, action_dim] (unnormalised; rewards in the data's units); runs without gradients.
Eigen::VectorXd inferRewards(const HeadModel& head, const Eigen::MatrixXd& states,
                             const Eigen::MatrixXd& actions);

}  // namespace hmd_planner
