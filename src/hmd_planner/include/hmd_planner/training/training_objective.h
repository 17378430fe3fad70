#pragma once

#include <ATen/core/Generator.h>
#include <torch/torch.h>
#include <yaml-cpp/yaml.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "hmd_planner/diffusion/gaussian_diffusion.h"
#include "hmd_planner/diffusion/mlp_heads.h"
#include "hmd_planner/diffusion/precision.h"
#include "hmd_planner/training/trajectory_dataset.h"

namespace hmd_planner {

//! What one network learns from a dataset: its module, how a batch's loss is drawn, and the
//! `network` section of the model's config.yaml that rebuilds it.
class TrainingObjective {
 public:
  virtual ~TrainingObjective() = default;
  virtual std::string kind() const = 0;
  virtual std::shared_ptr<torch::nn::Module> module() = 0;
  //! A fresh module of the same architecture (the trainer's EMA copy).
  virtual std::shared_ptr<torch::nn::Module> makeTwin() const = 0;
  //! Samples a batch from the dataset and returns its mean loss.
  virtual torch::Tensor loss(int64_t batch, at::Generator& generator) = 0;
  virtual void describe(YAML::Emitter& out) const = 0;
  virtual std::string samplerState() const = 0;
  virtual void setSamplerState(const std::string& state) = 0;
  //! Arithmetic of the trained module's layers (its EMA twin and saved weights stay float32).
  virtual void setPrecision(Precision precision) = 0;
};

//! How training windows are conditioned (inpainted observations).
enum class ConditionMode { kNone, kStart, kStartGoal };
ConditionMode parseConditionMode(const std::string& text);
std::string toString(ConditionMode mode);

//! One plan level's training windows. Level 0 means "not level-conditioned".
//! `conditions` lists the patterns of window indices whose observations are inpainted, one
//! drawn uniformly per batch: e.g. {0, 26} for a top-level plan from start to goal and
//! {0, 5, 10, ..., 25} for refining five parent segments at once. Empty: the objective's
//! ConditionMode.
struct LevelWindow {
  int level = 0;
  WindowSpec window;
  std::vector<std::vector<int>> conditions;
  //! The level's own trajectories (a recipe's `levels[i].datasets`), normalised with the
  //! objective's dataset's normaliser: e.g. the dense level on the recorded segments, whose
  //! actions are the data's own, while the jumpy levels learn from stitched rounds. Null: the
  //! objective's dataset.
  std::shared_ptr<const TrajectoryDataset> data{};
  //! The bags `data` was read from, recorded in the model's config.yaml.
  std::vector<std::string> data_bags{};
};

//! The observation-column conditioning a planner applies for a window's first (and last) state.
Inpainting conditionFromWindow(const torch::Tensor& x0, int obs_first_column, ConditionMode mode);
//! Inpaints the observations of x0 at the given window indices.
Inpainting conditionAtIndices(const torch::Tensor& x0, int obs_first_column,
                              const std::vector<int>& indices);
//! Throws std::invalid_argument unless every index lies inside the window.
void requireConditionIndices(const LevelWindow& level);

//! Trains the diffusion model on windows of every level, drawing one level per batch uniformly.
class DiffusionObjective : public TrainingObjective {
 public:
  //! `mixed_levels`: every batch holds every level in equal shares, each share with its own
  //! conditioning pattern, instead of one level (and one pattern) drawn per batch.
  DiffusionObjective(const TrajectoryDataset& dataset, const UNetConfig& unet,
                     DiffusionConfig diffusion, std::vector<LevelWindow> levels,
                     ConditionMode condition, uint64_t seed, bool mixed_levels = false);

  std::string kind() const override { return "diffusion"; }
  std::shared_ptr<torch::nn::Module> module() override { return diffusion_.model().ptr(); }
  std::shared_ptr<torch::nn::Module> makeTwin() const override;
  torch::Tensor loss(int64_t batch, at::Generator& generator) override;
  void describe(YAML::Emitter& out) const override;
  std::string samplerState() const override;
  void setSamplerState(const std::string& state) override;
  void setPrecision(Precision precision) override { diffusion_.model()->setPrecision(precision); }

  GaussianDiffusion& diffusion() { return diffusion_; }
  //! Windows level `level_index` draws from (its own data's, when it has any).
  int64_t validWindows(size_t level_index) const {
    return samplers_.at(level_index).validWindows();
  }
  //! Trajectories that hold a window of level `level_index` (of its own data, when it has any).
  int64_t trajectoriesHoldingWindows(size_t level_index) const {
    return samplers_.at(level_index).trajectoriesHoldingWindows();
  }
  //! Trajectories in the data level `level_index` draws from (its own data, when it has any).
  int64_t trajectories(size_t level_index) const {
    return samplers_.at(level_index).trajectories();
  }
  const std::vector<LevelWindow>& levels() const { return levels_; }

 private:
  torch::Tensor levelLoss(size_t level_index, int64_t batch, at::Generator& generator);

  UNetConfig unet_;
  GaussianDiffusion diffusion_;
  std::vector<LevelWindow> levels_;
  ConditionMode condition_;
  int obs_first_column_;
  std::vector<WindowSampler> samplers_;
  std::mt19937_64 level_rng_;  // draws the level, then the conditioning pattern
  bool mixed_levels_;
};

//! Fewer trajectories than this holding a level's windows earns that level a warning.
constexpr int64_t kFewWindowTrajectories = 100;

//! One line per level of `objective`: its window, how many window starts it draws from and in
//! how many of its data's trajectories. A level whose windows come from fewer than
//! kFewWindowTrajectories trajectories gets a line starting "warning:": its windows repeat a
//! few paths (a top level longer than the data's trajectories, say).
std::vector<std::string> levelWindowReport(const DiffusionObjective& objective);

//! Inverse dynamics (s_t, s_t+1) -> a_t or reward (s_t, a_t) -> r_t, MSE in normalised units.
class HeadObjective : public TrainingObjective {
 public:
  enum class Head { kInverseDynamics, kReward };
  HeadObjective(const TrajectoryDataset& dataset, Head head, std::vector<int> hidden,
                uint64_t seed);

  std::string kind() const override;
  std::shared_ptr<torch::nn::Module> module() override { return mlp_.ptr(); }
  std::shared_ptr<torch::nn::Module> makeTwin() const override;
  torch::Tensor loss(int64_t batch, at::Generator& generator) override;
  void describe(YAML::Emitter& out) const override;
  std::string samplerState() const override { return sampler_.rngState(); }
  void setSamplerState(const std::string& state) override { sampler_.setRngState(state); }
  void setPrecision(Precision precision) override { mlp_->setPrecision(precision); }

 private:
  Head head_;
  int obs_dim_;
  int action_dim_;
  Mlp mlp_;
  WindowSampler sampler_;
};

//! Adaptive Plan Pondering's depth predictor: (start xy, goal xy) -> the lowest level whose
//! top-level plan spans the steps between them. Pairs are drawn from the data at a uniform
//! distance d in [1, max span]; the label is the first level with level_spans[l] >= d.
class DepthObjective : public TrainingObjective {
 public:
  DepthObjective(const TrajectoryDataset& dataset, std::vector<int> level_spans,
                 std::vector<int> hidden, uint64_t seed);

  std::string kind() const override { return "depth"; }
  std::shared_ptr<torch::nn::Module> module() override { return mlp_.ptr(); }
  std::shared_ptr<torch::nn::Module> makeTwin() const override;
  torch::Tensor loss(int64_t batch, at::Generator& generator) override;
  void describe(YAML::Emitter& out) const override;
  std::string samplerState() const override;
  void setSamplerState(const std::string& state) override;
  void setPrecision(Precision precision) override { mlp_->setPrecision(precision); }

  //! Label for a distance in steps (1-based level).
  int levelFor(int distance) const;

 private:
  const TrajectoryDataset& dataset_;
  std::vector<int> spans_;
  Mlp mlp_;
  std::mt19937_64 rng_;
};

}  // namespace hmd_planner
