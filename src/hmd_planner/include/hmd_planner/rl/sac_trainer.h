#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "hmd_planner/rl/replay_buffer.h"
#include "hmd_planner/rl/sac_agent.h"
#include "hmd_sim/env.h"

namespace hmd_planner {

//! One SAC run: the recipe, its budget and its bookkeeping intervals.
struct SacTrainerConfig {
  int64_t total_steps = 1000000;  //!< environment steps (one update per step after warm-up)
  int64_t random_steps = 10000;   //!< uniform random actions first; updates start after them
  int batch = 256;
  int64_t buffer_capacity = 1000000;
  int64_t eval_every = 10000;  //!< deterministic-policy evaluation (and an actor snapshot)
  int eval_episodes = 5;
  int64_t checkpoint_every = 50000;  //!< at the first episode end after each multiple
  uint64_t seed = 0;
  SacHyperParameters hyper;
};

//! What the trainer reports while it runs.
struct SacProgress {
  int64_t step = 0;
  int64_t total = 0;
  double steps_per_second = 0.0;
  double last_eval_return = 0.0;  //!< NaN before the first evaluation
  double last_eval_score = 0.0;   //!< its D4RL-normalised score x100
  int64_t episodes = 0;
};

using EnvFactory = std::function<std::unique_ptr<hmd_sim::Env>()>;

//! Trains SAC on one scene, resumable exactly: a checkpoint (networks, optimisers, replay buffer,
//! every random generator and counter) is written atomically at episode ends, and run() started
//! again on the same directory continues from it as if it had never stopped.
//!
//! Output directory: run.yaml (the recipe; a resume must match it), eval.csv (step, returns,
//! normalised score, rates) and its plot learning-curve.png, train.csv (losses every 1000 steps),
//! actors/actor-<step>.pt (the actor at each evaluation), actor.pt (the latest), checkpoint/ (what
//! a resume reads).
class SacTrainer {
 public:
  SacTrainer(EnvFactory make_env, const SacTrainerConfig& config, std::string out_dir);

  //! Trains until `stop_at` steps (or total_steps if smaller), finishing the running episode and
  //! checkpointing there. Returns the step count reached.
  int64_t run(int64_t stop_at, const std::function<void(const SacProgress&)>& progress = {});

  //! Mean losses of each 1000-step window so far (this process only), for tests.
  const std::vector<SacUpdateStats>& lossHistory() const { return loss_history_; }
  int64_t step() const { return step_; }
  SacAgent& agent() { return *agent_; }

  //! Mean return of `episodes` deterministic-policy episodes from fixed seeds.
  double evaluate(int episodes, double* stderr_out = nullptr);

 private:
  void startEpisode();
  void checkpoint();
  bool resume();
  void appendCsv(const std::string& file, const std::string& header, const std::string& row);
  void truncateCsv(const std::string& file, int64_t last_step);

  EnvFactory make_env_;
  SacTrainerConfig config_;
  std::string out_dir_;
  std::unique_ptr<hmd_sim::Env> env_;
  std::unique_ptr<hmd_sim::Env> eval_env_;
  std::unique_ptr<SacAgent> agent_;
  ReplayBuffer buffer_;
  std::mt19937_64 sample_rng_;
  std::mt19937_64 action_rng_;
  int64_t step_ = 0;
  int64_t episodes_ = 0;
  int64_t next_checkpoint_ = 0;
  double episode_return_ = 0.0;
  int episode_length_ = 0;
  double last_eval_return_;
  double last_eval_score_ = 0.0;
  Eigen::VectorXd observation_;
  SacUpdateStats window_sum_;
  int window_updates_ = 0;
  std::vector<SacUpdateStats> loss_history_;
};

}  // namespace hmd_planner
