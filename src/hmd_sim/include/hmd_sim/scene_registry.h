#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hmd_sim/mujoco_env.h"
#include "hmd_sim/scene_adapter.h"

namespace hmd_sim {

//! Every scene of every family, sorted within each family: maze2d-*, then hopper, walker2d, then
//! kitchen.
std::vector<std::string> knownSceneNames();

//! The family a scene belongs to ("maze2d", "locomotion", "kitchen"); throws std::invalid_argument
//! listing knownSceneNames() for an unknown scene.
std::string sceneFamily(const std::string& scene);

//! Builds the scene of that name. The one place that lists the scene families: generic code
//! (the sim node, the episode runner) goes through it and never includes a family's headers.
//! Throws std::invalid_argument listing knownSceneNames() for an unknown scene.
std::unique_ptr<MujocoEnv> makeEnv(const std::string& scene);

//! The family adapter of a scene (what planners and evaluation ask of it). Throws
//! std::invalid_argument listing knownSceneNames() for an unknown scene.
std::shared_ptr<const SceneAdapter> makeSceneAdapter(const std::string& scene);

}  // namespace hmd_sim
