#pragma once

#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace hmd_sim {

//! Reads a required field of a YAML file; throws std::invalid_argument naming the file and the
//! field when it is missing or has the wrong type.
template <typename T>
T requireYamlField(const YAML::Node& root, const std::string& field, const std::string& file) {
  const YAML::Node node = root[field];
  if (!node) throw std::invalid_argument(file + ": missing field '" + field + "'");
  try {
    return node.as<T>();
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(file + ": field '" + field + "' has the wrong type (" + e.what() +
                                ")");
  }
}

//! A scene file's field 'name', which must be `expected` (the file's stem); throws
//! std::invalid_argument naming the file otherwise.
std::string requireSceneName(const YAML::Node& root, const std::string& expected,
                             const std::string& file);

//! A field naming a file beside `file` (a scene's MJCF), as an absolute path.
std::string requireSiblingFile(const YAML::Node& root, const std::string& field,
                               const std::string& file);

//! Parses a YAML file; throws std::invalid_argument naming the file when it is not valid YAML.
YAML::Node loadYamlFile(const std::string& file);

//! Stems of the .yaml files in `dir`, sorted (empty when `dir` does not exist).
std::vector<std::string> yamlFileStems(const std::string& dir);

//! `<dir>/<name>.yaml`, or std::invalid_argument "unknown scene 'name': expected one of ..."
//! listing the .yaml files of `dir`.
std::string sceneFilePath(const std::string& name, const std::string& dir);

}  // namespace hmd_sim
