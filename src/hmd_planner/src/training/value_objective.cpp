#include "hmd_planner/training/value_objective.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "hmd_planner/planning/model_files.h"

namespace hmd_planner {

RewardTarget parseRewardTarget(const std::string& text) {
  if (text == "recorded") return RewardTarget::kRecorded;
  if (text == "increase") return RewardTarget::kIncrease;
  throw std::invalid_argument("field 'reward' is '" + text +
                              "': expected recorded (the data's reward) or increase (its increase "
                              "over the previous step)");
}

std::string rewardTargetName(RewardTarget reward) {
  return reward == RewardTarget::kIncrease ? "increase" : "recorded";
}

std::vector<std::vector<float>> discountedReturns(const TrajectoryDataset& dataset,
                                                  const ValueTargetConfig& targets) {
  std::vector<std::vector<float>> returns(static_cast<size_t>(dataset.trajectories()));
  const int reward_column = dataset.rowWidth() - 1;
  const int horizon = targets.return_horizon;
  for (int64_t i = 0; i < dataset.trajectories(); ++i) {
    const int length = dataset.length(i);
    const bool terminated = dataset.terminated(i);
    std::vector<double> rewards(static_cast<size_t>(length));
    for (int t = 0; t < length; ++t) {
      rewards[static_cast<size_t>(t)] = dataset.row(i, t)[reward_column];
    }
    if (targets.reward == RewardTarget::kIncrease) {
      for (int t = length - 1; t > 0; --t) {
        rewards[static_cast<size_t>(t)] -= rewards[static_cast<size_t>(t - 1)];
      }
      if (length > 0) rewards.front() = 0.0;
    }
    if (terminated) rewards.back() += targets.termination_penalty;
    auto& out = returns[static_cast<size_t>(i)];
    out.resize(static_cast<size_t>(length));
    if (horizon == 0) {
      // Accumulated from the end in double precision: 0.997^1000 still weighs about 5%.
      double ahead = 0.0;
      for (int t = length - 1; t >= 0; --t) {
        ahead = rewards[static_cast<size_t>(t)] + targets.discount * ahead;
        out[static_cast<size_t>(t)] = static_cast<float>(ahead);
      }
      continue;
    }
    for (int t = 0; t < length; ++t) {
      if (!terminated && t + horizon > length) {
        out[static_cast<size_t>(t)] = std::numeric_limits<float>::quiet_NaN();
        continue;
      }
      double sum = 0.0;
      double weight = 1.0;
      for (int k = t; k < std::min(length, t + horizon); ++k) {
        sum += weight * rewards[static_cast<size_t>(k)];
        weight *= targets.discount;
      }
      out[static_cast<size_t>(t)] = static_cast<float>(sum);
    }
  }
  return returns;
}

ValueObjective::ValueObjective(const TrajectoryDataset& dataset, ValueConfig network, int n_steps,
                               ValueTargetConfig targets, uint64_t seed)
    : config_(network),
      targets_(targets),
      schedule_(n_steps),
      obs_offset_(network.include_actions ? dataset.actionDim() : 0),
      value_(nullptr),
      sampler_(dataset, WindowSpec{network.horizon, network.stride, network.include_actions}, seed),
      returns_(discountedReturns(dataset, targets)) {
  if (!(targets.discount > 0.0 && targets.discount <= 1.0)) {
    throw std::invalid_argument("value: field 'discount' must be in (0, 1]");
  }
  if (targets.return_horizon < 0) {
    throw std::invalid_argument("value: field 'return_horizon' must be >= 0 (0: to the end)");
  }
  if (network.transition_dim != obs_offset_ + dataset.obsDim()) {
    throw std::invalid_argument(
        "value: transition_dim " + std::to_string(network.transition_dim) + " is not the data's " +
        (network.include_actions ? "action_dim + obs_dim (" : "obs_dim (include_actions false: ") +
        std::to_string(obs_offset_ + dataset.obsDim()) + ")");
  }
  torch::manual_seed(seed);
  value_ = ValueFunction(network);
  // Standardise over the window starts the sampler can draw that have a target, each once.
  double sum = 0.0;
  double square = 0.0;
  int64_t count = 0;
  for (int64_t i = 0; i < dataset.trajectories(); ++i) {
    const int starts = dataset.length(i) - (network.horizon - 1) * network.stride;
    for (int t = 0; t < starts; ++t) {
      const double v = returns_[static_cast<size_t>(i)][static_cast<size_t>(t)];
      if (std::isnan(v)) continue;
      sum += v;
      square += v * v;
      ++count;
    }
  }
  if (count == 0) {
    throw std::invalid_argument("value: no window start has " +
                                std::to_string(targets.return_horizon) +
                                " steps ahead (field 'return_horizon') in a trajectory that did "
                                "not terminate");
  }
  mean_ = sum / static_cast<double>(count);
  std_ = std::sqrt(std::max(square / static_cast<double>(count) - mean_ * mean_, 0.0));
  if (std_ < 1e-6) std_ = 1.0;  // every window worth the same: nothing to scale
}

std::shared_ptr<torch::nn::Module> ValueObjective::makeTwin() const {
  return ValueFunction(config_).ptr();
}

void ValueObjective::setPrecision(Precision precision) {
  if (precision != Precision::kFloat32) {
    throw std::invalid_argument("value: trainer field 'precision' must be fp32 for a value head");
  }
}

torch::Tensor ValueObjective::loss(int64_t batch, at::Generator& generator) {
  std::vector<std::pair<int64_t, int>> origins;
  const torch::Tensor x0 = sampler_.sample(batch, &origins);
  torch::Tensor target = torch::zeros({batch});
  torch::Tensor has_target = torch::ones({batch});
  float* dst = target.data_ptr<float>();
  float* mask = has_target.data_ptr<float>();
  for (int64_t b = 0; b < batch; ++b) {
    const auto& [trajectory, start] = origins[static_cast<size_t>(b)];
    const float v = returns_[static_cast<size_t>(trajectory)][static_cast<size_t>(start)];
    if (std::isnan(v)) {
      mask[b] = 0.0F;  // a fixed-horizon return that runs past the trajectory's end
      continue;
    }
    dst[b] = static_cast<float>((v - mean_) / std_);
  }
  const torch::Tensor t = torch::randint(schedule_.steps, {batch}, generator, torch::kLong);
  const torch::Tensor noise = torch::randn(x0.sizes(), generator, x0.options());
  const torch::Tensor ac = schedule_.alphas_cumprod.index_select(0, t).view({-1, 1, 1});
  const torch::Tensor x_t = conditionFromWindow(x0, obs_offset_, ConditionMode::kStart)
                                .apply(torch::sqrt(ac) * x0 + torch::sqrt(1 - ac) * noise);
  const torch::Tensor error = value_->forward(x_t, t) - target;
  return (error.square() * has_target).sum() / has_target.sum().clamp_min(1.0);
}

void ValueObjective::describe(YAML::Emitter& out) const {
  out << YAML::BeginMap;
  out << YAML::Key << "value" << YAML::Value;
  emitConfig(out, config_);
  out << YAML::Key << "diffusion" << YAML::Value << YAML::BeginMap << YAML::Key << "n_steps"
      << YAML::Value << schedule_.steps << YAML::EndMap;
  out << YAML::Key << "discount" << YAML::Value << targets_.discount;
  out << YAML::Key << "termination_penalty" << YAML::Value << targets_.termination_penalty;
  out << YAML::Key << "return_horizon" << YAML::Value << targets_.return_horizon;
  out << YAML::Key << "reward" << YAML::Value << rewardTargetName(targets_.reward);
  out << YAML::Key << "target_mean" << YAML::Value << mean_;
  out << YAML::Key << "target_std" << YAML::Value << std_;
  out << YAML::EndMap;
}

}  // namespace hmd_planner
