#pragma once

#include <string>
#include <vector>

#include "hmd_sim/maze_layout.h"
#include "hmd_sim/normalized_score.h"

namespace hmd_sim {

//! Everything a scene file (models/maze2d/<name>.yaml) says about a Maze2D scene.
struct SceneSpec {
  std::string name;
  MazeLayout layout;
  int episode_steps = 0;
  ReferenceScores reference;
  std::string reference_source;
};

//! Directory holding the shipped scene files.
std::string defaultSceneDir();

//! Names of the scenes found in `dir`, sorted.
std::vector<std::string> knownScenes(const std::string& dir = defaultSceneDir());

//! Loads `<dir>/<name>.yaml`. Throws std::invalid_argument for an unknown scene (listing the known
//! ones) and for any missing or malformed field (naming the file and the field).
SceneSpec loadSceneSpec(const std::string& name, const std::string& dir = defaultSceneDir());

}  // namespace hmd_sim
