#pragma once

#include <string>
#include <vector>

#include "hmd_sim/env.h"
#include "hmd_sim/mujoco_model.h"
#include "hmd_sim/scene_shapes.h"

namespace hmd_sim {

//! An Env simulated by MuJoCo: owns the compiled model and its data, steps the physics
//! `frameSkip()` timesteps per control period, and turns MuJoCo's failures (a rejected model,
//! a diverged step) into MujocoError instead of MuJoCo's print-and-exit.
class MujocoEnv : public Env {
 public:
  double dt() const override { return model_->opt.timestep * frame_skip_; }
  int frameSkip() const { return frame_skip_; }

  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }

  //! Every primitive geom (meshes and height fields left out) in its body's frame; world geoms
  //! have body "". A plane of infinite size (0) is drawn `infinite_plane` metres wide.
  std::vector<SceneShape> geomShapes(double infinite_plane = 20.0) const;
  //! Name of a body ("body_<id>" when it has none).
  std::string bodyName(int body) const;

  //! Names of the hinge and slide joints, in qpos order (what sensor_msgs/JointState carries).
  std::vector<std::string> jointNames() const;
  //! Positions and velocities of jointNames(), in the same order.
  void jointStates(std::vector<double>& positions, std::vector<double>& velocities) const;

 protected:
  //! Takes a compiled model (loadModelFromXml or loadModelFromFile) and the physics timesteps per
  //! control period.
  MujocoEnv(MjModelPtr model, int frame_skip);

  mjData* mutableData() { return data_.get(); }
  //! Runs frameSkip() physics steps under the current ctrl; throws MujocoError when MuJoCo warns
  //! of a diverged state (it would otherwise reset the data silently).
  void simulate();
  //! simulate(), with the bias forces (gravity, Coriolis) of the first `dofs` degrees of freedom
  //! cancelled at every physics step, as a robot's own controller compensates gravity (MuJoCo 2.2
  //! has no gravcomp attribute).
  void simulateCompensatingBias(int dofs);

 private:
  MjModelPtr model_;
  MjDataPtr data_;
  int frame_skip_ = 1;
};

}  // namespace hmd_sim
