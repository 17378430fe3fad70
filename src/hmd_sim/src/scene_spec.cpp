#include "hmd_sim/scene_spec.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace hmd_sim {
namespace {

template <typename T>
T requireField(const YAML::Node& root, const std::string& field, const std::string& file) {
  const YAML::Node node = root[field];
  if (!node) throw std::invalid_argument(file + ": missing field '" + field + "'");
  try {
    return node.as<T>();
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(file + ": field '" + field + "' has the wrong type (" + e.what() +
                                ")");
  }
}

}  // namespace

std::string defaultSceneDir() { return HMD_SIM_SCENE_DIR; }

std::vector<std::string> knownScenes(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

SceneSpec loadSceneSpec(const std::string& name, const std::string& dir) {
  const std::string file = dir + "/" + name + ".yaml";
  if (!std::filesystem::exists(file)) {
    std::string known;
    for (const auto& scene : knownScenes(dir)) known += (known.empty() ? "" : ", ") + scene;
    throw std::invalid_argument("unknown scene '" + name + "': expected one of " + known);
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(file + ": not valid YAML (" + e.what() + ")");
  }
  SceneSpec spec{requireField<std::string>(root, "name", file),
                 MazeLayout{},
                 requireField<int>(root, "episode_steps", file),
                 {requireField<double>(root, "ref_min_score", file),
                  requireField<double>(root, "ref_max_score", file)},
                 requireField<std::string>(root, "ref_source", file)};
  if (spec.name != name) {
    throw std::invalid_argument(file + ": field 'name' is '" + spec.name + "', expected '" + name +
                                "'");
  }
  try {
    spec.layout =
        MazeLayout::fromRows(requireField<std::vector<std::string>>(root, "layout", file));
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
