#pragma once

#include <string>
#include <vector>

#include "hmd_sim/maze_layout.h"

namespace hmd_sim {

//! Normalised score x100 = 100 * (R - min) / (max - min), as D4RL defines it.
struct ReferenceScores {
  double min = 0.0;  //!< return of a uniformly random policy
  double max = 0.0;  //!< return of the expert (waypoint) controller
  double normalize(double episode_return) const {
    return 100.0 * (episode_return - min) / (max - min);
  }
};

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
