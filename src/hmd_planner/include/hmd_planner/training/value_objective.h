#pragma once

#include <string>
#include <vector>

#include "hmd_planner/diffusion/diffusion_schedule.h"
#include "hmd_planner/guidance/value_function.h"
#include "hmd_planner/training/training_objective.h"

namespace hmd_planner {

//! What a window's value is: Diffuser's discounted return-to-go from the window's first step to
//! the end of the trajectory it was cut from in the training data (a 10-step segment or a PTE
//! trajectory: the extendable setting withholds the parent episode), with the termination
//! penalty added to a terminated trajectory's last reward.
//!
//! `return_horizon` K > 0 makes it a fixed-horizon return: the discounted rewards of the K steps
//! from the window's first, the penalty counted when the trajectory terminates within them. A
//! stitched PTE trajectory ends where its last target happened to end, so a return to its end
//! mostly measures how much of it is left; K steps ahead do not depend on that. Starts with
//! fewer than K steps left in a trajectory that did not terminate have no target.
//!
//! `reward` picks what the return sums: the data's reward as recorded, or its increase over the
//! previous step (0 at a trajectory's first step). Where the reward counts what is done so far,
//! as Kitchen's counts the subtasks done, the increase is the completions: the return to a
//! stitched trajectory's end then counts the completions ahead of the window instead of growing
//! with how much of the trajectory is left.
enum class RewardTarget { kRecorded, kIncrease };

struct ValueTargetConfig {
  double discount = 0.997;
  double termination_penalty = -100.0;
  int return_horizon = 0;  // 0: to the trajectory's end
  RewardTarget reward = RewardTarget::kRecorded;
};

//! "recorded" or "increase"; anything else throws std::invalid_argument naming field 'reward'.
RewardTarget parseRewardTarget(const std::string& text);
std::string rewardTargetName(RewardTarget reward);

//! The target at every step of every trajectory, returns[trajectory][t]; NaN where a
//! fixed-horizon return has fewer than `return_horizon` steps to sum.
std::vector<std::vector<float>> discountedReturns(const TrajectoryDataset& dataset,
                                                  const ValueTargetConfig& targets);

//! Diffuser's value training: windows (actions and observations, or for the state plans of HD's
//! and HM-Diffuser's top levels observations `stride` steps apart) noised to a uniform step t,
//! the first observation inpainted as the sampler would, regressed with MSE onto their
//! return-to-go, standardised by the training data's mean and deviation (written into the
//! model's config.yaml, so the loaded head answers in returns).
class ValueObjective : public TrainingObjective {
 public:
  //! Throws std::invalid_argument when no trajectory holds a window of `network.horizon` with a
  //! target.
  ValueObjective(const TrajectoryDataset& dataset, ValueConfig network, int n_steps,
                 ValueTargetConfig targets, uint64_t seed);

  std::string kind() const override { return "value"; }
  std::shared_ptr<torch::nn::Module> module() override { return value_.ptr(); }
  std::shared_ptr<torch::nn::Module> makeTwin() const override;
  torch::Tensor loss(int64_t batch, at::Generator& generator) override;
  void describe(YAML::Emitter& out) const override;
  std::string samplerState() const override { return sampler_.rngState(); }
  void setSamplerState(const std::string& state) override { sampler_.setRngState(state); }
  //! The value head trains in float32 only; bf16 throws std::invalid_argument.
  void setPrecision(Precision precision) override;

 private:
  ValueConfig config_;
  ValueTargetConfig targets_;
  DiffusionSchedule schedule_;
  int obs_offset_;  // the observation's first column in a window step (after the actions, if any)
  ValueFunction value_;
  WindowSampler sampler_;
  std::vector<std::vector<float>> returns_;
  double mean_ = 0.0;
  double std_ = 1.0;
};

}  // namespace hmd_planner
