#pragma once

#include <string>
#include <utility>
#include <vector>

#include "hmd_sim/mujoco_env.h"

namespace hmd_sim {

//! Everything a locomotion scene file (models/locomotion/<name>.yaml) says: gym's reward,
//! health and reset constants for one planar walker.
struct LocomotionSpec {
  std::string name;
  std::string model_file;  //!< absolute path of the MJCF
  int frame_skip = 4;
  int episode_steps = 1000;
  double forward_reward_weight = 1.0;
  double healthy_reward = 1.0;
  double ctrl_cost_weight = 1e-3;
  double reset_noise_scale = 5e-3;
  double velocity_clip = 10.0;
  std::pair<double, double> healthy_z;      //!< open interval for the torso height qpos[1]
  std::pair<double, double> healthy_angle;  //!< open interval for the torso pitch qpos[2]
  double healthy_state_max = 0.0;           //!< |qpos[2:]|, |qvel| < this; 0: no such check
  ReferenceScores reference;
  std::string reference_source;
};

//! Directory of the shipped locomotion scene files.
std::string defaultLocomotionSceneDir();
//! Names of the locomotion scenes in `dir`, sorted.
std::vector<std::string> locomotionScenes(const std::string& dir = defaultLocomotionSceneDir());
//! Loads `<dir>/<name>.yaml`. Throws std::invalid_argument for an unknown scene (listing the
//! known ones) and for any missing or malformed field (naming the file and the field).
LocomotionSpec loadLocomotionSpec(const std::string& name,
                                  const std::string& dir = defaultLocomotionSceneDir());

//! Gym's planar walkers (Hopper, Walker2d) with D4RL's conventions:
//! - observation = qpos[1:] ++ clip(qvel, +-velocity_clip) (the x position is left out);
//! - state = qpos ++ qvel, unclipped, with x (what setState takes and datasets keep);
//! - reward = w_f * (x' - x) / dt + healthy_reward - ctrl_cost_weight * |a|^2, where a is the
//!   action clipped to [-1, 1] as D4RL's NormalizedBoxEnv clips it;
//! - the episode terminates as soon as the state is unhealthy (height or pitch outside their open
//!   intervals, a non-finite state, or a magnitude past healthy_state_max) and truncates after
//!   episode_steps steps;
//! - reset: qpos0 + U(+-reset_noise_scale) and qvel U(+-reset_noise_scale), from the seed.
class LocomotionEnv : public MujocoEnv {
 public:
  explicit LocomotionEnv(LocomotionSpec spec);
  //! Loads the shipped scene file of that name.
  explicit LocomotionEnv(const std::string& scene);

  const std::string& name() const override { return spec_.name; }
  int obsDim() const override { return model()->nq - 1 + model()->nv; }
  int actionDim() const override { return model()->nu; }
  int stateDim() const override { return model()->nq + model()->nv; }
  int episodeSteps() const override { return spec_.episode_steps; }
  Bounds observationBounds() const override;
  Bounds actionBounds() const override;
  ReferenceScores referenceScores() const override { return spec_.reference; }

  Eigen::VectorXd observation() const override;
  Eigen::VectorXd state() const override;
  //! x_position and x_velocity (of the last step), as gym's v3 info reports them.
  EnvInfo info() const override;

  const LocomotionSpec& spec() const { return spec_; }
  //! Whether the current state passes every health check.
  bool isHealthy() const { return unhealthyReason().empty(); }

 protected:
  //! Start: empty (the noisy initial pose) or a full state (stateDim() values). No goal.
  void resetScene(const ResetRequest& request) override;
  double advance(const Eigen::VectorXd& action) override;
  void writeState(const Eigen::VectorXd& state) override;
  bool isTerminal() const override { return !isHealthy(); }
  std::string terminalReason() const override { return unhealthyReason(); }

 private:
  //! Empty when healthy; otherwise the first failed check, e.g. "torso height 0.612 <= 0.7".
  std::string unhealthyReason() const;

  LocomotionSpec spec_;
  double x_velocity_ = 0.0;
};

}  // namespace hmd_sim
