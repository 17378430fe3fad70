#pragma once

#include <string>
#include <vector>

#include "hmd_sim/normalized_score.h"
#include "hmd_sim/scenes/maze2d/maze_layout.h"

namespace hmd_sim {

//! Everything a scene file (models/maze2d/<name>.yaml) says about a Maze2D scene.
struct Maze2dSpec {
  std::string name;
  MazeLayout layout;
  int episode_steps = 0;
  ReferenceScores reference;
  std::string reference_source;
};

//! Directory holding the shipped scene files.
std::string maze2dSceneDir();

//! Names of the scenes found in `dir`, sorted.
std::vector<std::string> maze2dScenes(const std::string& dir = maze2dSceneDir());

//! Loads `<dir>/<name>.yaml`. Throws std::invalid_argument for an unknown scene (listing the known
//! ones) and for any missing or malformed field (naming the file and the field).
Maze2dSpec loadMaze2dSpec(const std::string& name, const std::string& dir = maze2dSceneDir());

}  // namespace hmd_sim
