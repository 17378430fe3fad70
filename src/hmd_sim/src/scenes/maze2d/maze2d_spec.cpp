#include "hmd_sim/scenes/maze2d/maze2d_spec.h"

#include <cmath>
#include <stdexcept>

#include "hmd_sim/yaml_fields.h"

namespace hmd_sim {

std::string maze2dSceneDir() { return HMD_SIM_SCENE_DIR; }

std::vector<std::string> maze2dScenes(const std::string& dir) { return yamlFileStems(dir); }

Maze2dSpec loadMaze2dSpec(const std::string& name, const std::string& dir) {
  const std::string file = sceneFilePath(name, dir);
  const YAML::Node root = loadYamlFile(file);
  Maze2dSpec spec{requireSceneName(root, name, file),
                  MazeLayout{},
                  requireYamlField<int>(root, "episode_steps", file),
                  {requireYamlField<double>(root, "ref_min_score", file),
                   requireYamlField<double>(root, "ref_max_score", file)},
                  requireYamlField<std::string>(root, "ref_source", file)};
  try {
    spec.layout =
        MazeLayout::fromRows(requireYamlField<std::vector<std::string>>(root, "layout", file));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(file + ": field 'layout': " + e.what());
  }
  if (spec.episode_steps <= 0) {
    throw std::invalid_argument(file + ": field 'episode_steps' must be positive");
  }
  if (!std::isfinite(spec.reference.min) || !std::isfinite(spec.reference.max)) {
    throw std::invalid_argument(file + ": fields 'ref_min_score'/'ref_max_score' must be finite");
  }
  return spec;
}

}  // namespace hmd_sim
