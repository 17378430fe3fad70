#include "hmd_sim/yaml_fields.h"

#include <algorithm>
#include <filesystem>

namespace hmd_sim {

YAML::Node loadYamlFile(const std::string& file) {
  try {
    return YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(file + ": not valid YAML (" + e.what() + ")");
  }
}

std::string requireSceneName(const YAML::Node& root, const std::string& expected,
                             const std::string& file) {
  const auto name = requireYamlField<std::string>(root, "name", file);
  if (name != expected) {
    throw std::invalid_argument(file + ": field 'name' is '" + name + "', expected '" + expected +
                                "'");
  }
  return name;
}

std::string requireSiblingFile(const YAML::Node& root, const std::string& field,
                               const std::string& file) {
  return (std::filesystem::path(file).parent_path() /
          requireYamlField<std::string>(root, field, file))
      .string();
}

std::vector<std::string> yamlFileStems(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string sceneFilePath(const std::string& name, const std::string& dir) {
  const std::string file = dir + "/" + name + ".yaml";
  if (!std::filesystem::exists(file)) {
    std::string known;
    for (const auto& scene : yamlFileStems(dir)) known += (known.empty() ? "" : ", ") + scene;
    throw std::invalid_argument("unknown scene '" + name + "': expected one of " + known);
  }
  return file;
}

}  // namespace hmd_sim
