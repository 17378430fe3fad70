#pragma once

#include <torch/torch.h>

#include <functional>
#include <string>
#include <vector>

#include "hmd_planner/diffusion/normalizer.h"
#include "hmd_planner/diffusion/precision.h"
#include "hmd_planner/training/data_parallel.h"
#include "hmd_planner/training/training_objective.h"

namespace hmd_planner {

struct TrainerConfig {
  int64_t steps = 100000;
  int64_t batch = 32;
  double learning_rate = 2e-4;
  double ema_decay = 0.995;  //!< Diffuser: 0.995, updated every 10 steps from step 2000
  int64_t ema_start = 2000;
  int64_t ema_every = 10;
  double grad_clip = 0.0;  //!< max gradient norm; 0 disables clipping
  int64_t log_every = 100;
  int64_t checkpoint_every = 1000;
  uint64_t seed = 0;
  int threads = 2;
  //! Arithmetic of the trained network's convolutions and linear layers (precision.h); the
  //! master weights, Adam's state, the EMA copy and the loss are float32 either way.
  Precision precision = Precision::kFloat32;
};

TrainerConfig parseTrainerConfig(const YAML::Node& node, const std::string& where);
void emitConfig(YAML::Emitter& out, const TrainerConfig& config);

//! Where the model came from, written into config.yaml.
struct Provenance {
  std::string scene;
  int obs_dim = 0;
  int action_dim = 0;
  std::vector<std::string> datasets;
  std::string git_commit;
  //! Steps at which the run restarted from stored weights with a fresh optimiser
  //! (Trainer::startFromModel), so a model trained in stages says where Adam began again.
  std::vector<int64_t> restarts;
};

//! One row of the training log.
struct TrainLogRow {
  int64_t step = 0;
  double loss = 0.0;
  double steps_per_second = 0.0;
  double seconds = 0.0;
};

//! One point of the plan-validity curve.
struct ValidityRow {
  int64_t step = 0;
  double valid_share = 0.0;
  double seconds = 0.0;  //!< time the probe took
};

//! Measures the EMA network while it trains (plan validity); sees the network, returns a share.
using TrainingProbe = std::function<double(const std::shared_ptr<torch::nn::Module>& ema)>;

//! Adam + EMA + gradient clipping over a TrainingObjective. Writes into `model_dir`:
//! config.yaml and weights.pt (the EMA network, what planners sample with), train_log.csv,
//! plan_validity.csv when a probe is set (measured at every checkpoint), and checkpoint/ (raw
//! and EMA weights, optimiser, RNG states, both logs) from which resume() continues the exact
//! run. Every file is replaced atomically.
//!
//! Data parallel (world_size > 1): ranks start from the average of their initial weights,
//! average gradients after every backward, and only rank 0 writes files. Resume restores rank
//! 0's sampler exactly; other ranks continue with their own generator states.
class Trainer {
 public:
  Trainer(TrainingObjective& objective, const Normalizer& normalizer, TrainerConfig config,
          Provenance provenance, std::string model_dir, const DataParallelConfig& parallel = {});

  //! Trains up to config.steps. With resume, continues from checkpoint/ (fails if absent).
  //! `on_log` sees every logged row (for progress lines).
  void run(bool resume, const std::function<void(const TrainLogRow&)>& on_log = {});

  //! Before run(false): continues a model directory written by exportModel (its weights.pt,
  //! float32 or float16, into both the network and its EMA copy; its step count, seconds and
  //! logs) with a fresh Adam and a batch stream seeded by the step, so a stage of training can
  //! resume on a machine that has only the committed model and not the checkpoint. The restart
  //! step is recorded in the provenance. ModelError when the directory is not a model of this
  //! kind or its step count is not below config.steps.
  void startFromModel(const std::string& model_dir);

  //! Runs `probe` on the EMA network at every checkpoint (rank 0 only); it must not touch the
  //! trainer's generator, so a probed run trains exactly as an unprobed one.
  void setProbe(TrainingProbe probe) { probe_ = std::move(probe); }

  int64_t step() const { return step_; }
  const std::vector<TrainLogRow>& log() const { return log_; }
  const std::vector<ValidityRow>& validity() const { return validity_; }
  //! Writes config.yaml and weights.pt for the current EMA network.
  void exportModel() const;

 private:
  void updateEma();
  void saveCheckpoint() const;
  void loadCheckpoint();
  void writeLog() const;
  void runProbe();

  TrainingObjective& objective_;
  Normalizer normalizer_;
  TrainerConfig config_;
  Provenance provenance_;
  std::string dir_;
  std::shared_ptr<torch::nn::Module> model_;
  std::shared_ptr<torch::nn::Module> ema_;
  std::unique_ptr<torch::optim::Adam> optimizer_;
  GradientAverager averager_;
  at::Generator generator_;
  int64_t step_ = 0;
  double seconds_ = 0.0;
  std::vector<TrainLogRow> log_;
  TrainingProbe probe_;
  std::vector<ValidityRow> validity_;
};

}  // namespace hmd_planner
