#pragma once

#include <random>
#include <string>
#include <vector>

#include "hmd_sim/mujoco_env.h"
#include "hmd_sim/scenes/kitchen/kitchen_spec.h"

namespace hmd_sim {

//! Franka Kitchen with D4RL's kitchen-*-v0 conventions (docs/kitchen.md):
//! - observation (60) = robot qpos 9 ++ object qpos 21, each with uniform observation noise when
//!   the spec enables it, ++ the goal (30: zeros except the task set's subtask coordinates);
//! - action a in [-1, 1]^9 (clipped) -> joint velocity clip(a * action_scale, +-velocity_limit);
//!   each position servo's target = the last observed (noisy) robot qpos + velocity * dt, clipped
//!   to the position bounds; the robot's gravity is compensated as the Panda's controller does;
//! - reward = the number of the task set's remaining subtasks that this step completes (D4RL's
//!   online env removes a subtask once done, judged on the noisy object observation); the
//!   episode terminates when every subtask is done and truncates after episode_steps;
//! - state (59) = qpos 30 ++ qvel 29, noiseless; reset from the spec's init_qpos (or a state),
//!   the seed drawing the observation noise.
class KitchenEnv : public MujocoEnv {
 public:
  explicit KitchenEnv(KitchenSpec spec);
  //! Loads the shipped scene file of that name.
  explicit KitchenEnv(const std::string& scene);

  static constexpr int kCoordinates = KitchenSpec::kCoordinates;

  const std::string& name() const override { return spec_.name; }
  int obsDim() const override { return 2 * kCoordinates; }
  int actionDim() const override { return spec_.robot_dofs; }
  int stateDim() const override { return model()->nq + model()->nv; }
  int episodeSteps() const override { return spec_.episode_steps; }
  Bounds observationBounds() const override;
  Bounds actionBounds() const override;
  ReferenceScores referenceScores() const override { return spec_.reference; }

  Eigen::VectorXd observation() const override { return observation_; }
  Eigen::VectorXd state() const override;
  //! Per subtask of the scene (all seven): 1 while it is within the threshold of its goal
  //! (noiseless), else 0; "completed": the task set's subtasks done so far this episode.
  EnvInfo info() const override;

  std::vector<std::string> taskSets() const override { return spec_.taskSetNames(); }
  void setTaskSet(const std::string& task) override;
  std::string taskSet() const override { return task_set_.name; }

  //! "task set <name>: <n> of <m> done", then "<subtask>: done" or "<subtask>: to do" per subtask.
  std::vector<std::string> statusLines() const override;

  const KitchenSpec& spec() const { return spec_; }
  //! The task set's subtasks not yet done this episode, in the set's order.
  const std::vector<std::string>& remainingSubtasks() const { return remaining_; }
  //! Turns observation noise on or off (the spec's default on); takes effect at the next
  //! observation.
  void setObservationNoise(bool enabled) { noise_enabled_ = enabled; }
  //! Whether finishing the task set ends the episode (D4RL's online env: yes). Recording a
  //! demonstration switches it off so the demonstration runs to its end, as D4RL's were recorded.
  void setTerminateWhenDone(bool enabled) { terminate_when_done_ = enabled; }

 protected:
  //! Start: empty (the spec's init_qpos at rest) or a full state (stateDim() values). The task
  //! set picks the goal, so a goal is refused.
  void resetScene(const ResetRequest& request) override;
  double advance(const Eigen::VectorXd& action) override;
  void writeState(const Eigen::VectorXd& state) override;
  bool isTerminal() const override { return terminate_when_done_ && remaining_.empty(); }
  std::string terminalReason() const override;

 private:
  //! Draws a new noisy observation of the current simulator state.
  void observe();
  //! Whether this episode has rewarded `subtask` (it left the remaining list).
  bool subtaskDone(const std::string& subtask) const;

  KitchenSpec spec_;
  KitchenTaskSet task_set_;
  Eigen::VectorXd goal_;  //!< the task set's goal coordinates, the observation's tail
  std::vector<std::string> remaining_;
  bool noise_enabled_ = true;
  bool terminate_when_done_ = true;
  std::mt19937_64 noise_rng_;
  Eigen::VectorXd observation_;
};

}  // namespace hmd_sim
