#pragma once

#include <torch/torch.h>

#include <string>

#include "hmd_planner/diffusion/mlp_heads.h"

namespace hmd_planner {

//! The standard SAC recipe (Haarnoja et al. 2018, v2 with automatic temperature).
struct SacHyperParameters {
  int hidden = 256;             //!< two hidden layers of this width in actor and critics
  double learning_rate = 3e-4;  //!< Adam, for actor, critics and temperature
  double discount = 0.99;
  double polyak = 0.005;  //!< target networks move this far towards the critics per update
  double initial_alpha = 1.0;
};

//! Losses and temperature of one update, for logs and the resume test.
struct SacUpdateStats {
  double critic_loss = 0.0;
  double actor_loss = 0.0;
  double alpha = 0.0;
  double entropy = 0.0;  //!< -mean log pi of the sampled actions
};

//! tanh-Gaussian actor, twin Q critics with Polyak-averaged targets, and the entropy temperature
//! tuned towards -action_dim. Runs on the CPU in float32.
class SacAgent {
 public:
  SacAgent(int obs_dim, int action_dim, const SacHyperParameters& hyper, uint64_t seed);

  //! Actions in [-1, 1] for a batch of observations ([B, obs_dim] float32): sampled, or the
  //! mean's tanh when `deterministic`.
  torch::Tensor act(const torch::Tensor& observations, bool deterministic);
  //! One gradient step of critics, actor and temperature on a batch.
  SacUpdateStats update(const torch::Tensor& observations, const torch::Tensor& actions,
                        const torch::Tensor& rewards, const torch::Tensor& next_observations,
                        const torch::Tensor& terminals);

  //! Everything training needs to continue exactly: networks, targets, temperature, the three
  //! optimisers' moments and the sampling generator.
  void save(torch::serialize::OutputArchive& archive) const;
  void load(torch::serialize::InputArchive& archive);
  //! The actor alone (what collection and evaluation load).
  void saveActor(const std::string& path) const;
  void loadActor(const std::string& path);

  int obsDim() const { return obs_dim_; }
  int actionDim() const { return action_dim_; }
  double alpha() const { return log_alpha_.exp().item<double>(); }

 private:
  //! Reparameterised sample and its log-probability under the squashed Gaussian.
  std::pair<torch::Tensor, torch::Tensor> sampleWithLogProb(const torch::Tensor& observations);
  torch::Tensor minQ(Mlp& q1, Mlp& q2, const torch::Tensor& observations,
                     const torch::Tensor& actions);

  int obs_dim_;
  int action_dim_;
  SacHyperParameters hyper_;
  double target_entropy_;
  Mlp actor_{nullptr}, q1_{nullptr}, q2_{nullptr}, q1_target_{nullptr}, q2_target_{nullptr};
  torch::Tensor log_alpha_;
  std::unique_ptr<torch::optim::Adam> actor_optimizer_, critic_optimizer_, alpha_optimizer_;
  at::Generator generator_;
};

//! The actor of a trained SAC policy, loaded for acting only (collection, evaluation).
class SacPolicy {
 public:
  SacPolicy(const std::string& actor_file, int obs_dim, int action_dim, int hidden = 256);
  //! One action in [-1, 1]: sampled from the policy with `generator`, or its mean's tanh.
  torch::Tensor act(const torch::Tensor& observation, bool deterministic, at::Generator& generator);

 private:
  Mlp actor_{nullptr};
  int action_dim_;
};

}  // namespace hmd_planner
