#include "hmd_sim/scenes/kitchen/kitchen_spec.h"

#include <cmath>
#include <set>
#include <stdexcept>

#include "hmd_sim/yaml_fields.h"

namespace hmd_sim {
namespace {

Eigen::VectorXd requireVector(const YAML::Node& root, const std::string& field,
                              const std::string& file, int size) {
  const auto values = requireYamlField<std::vector<double>>(root, field, file);
  if (static_cast<int>(values.size()) != size) {
    throw std::invalid_argument(file + ": field '" + field + "' must have " + std::to_string(size) +
                                " values, got " + std::to_string(values.size()));
  }
  Eigen::VectorXd vector(size);
  for (int i = 0; i < size; ++i) {
    if (!std::isfinite(values[i])) {
      std::string message = file;
      message += ": field '" + field + "' entry " + std::to_string(i) + " is not finite";
      throw std::invalid_argument(message);
    }
    vector[i] = values[i];
  }
  return vector;
}

template <typename T>
std::string joinNames(const std::vector<T>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + item.name;
  return text;
}

KitchenSubtask parseSubtask(const std::string& name, const YAML::Node& node,
                            const std::string& file) {
  const std::string field = "subtasks." + name;
  KitchenSubtask subtask;
  subtask.name = name;
  subtask.indices = requireYamlField<std::vector<int>>(node, "indices", file + " (" + field + ")");
  if (subtask.indices.empty()) {
    throw std::invalid_argument(file + ": field '" + field + ".indices' must not be empty");
  }
  for (const int index : subtask.indices) {
    if (index < 9 || index >= KitchenSpec::kCoordinates) {
      std::string message = file;
      message += ": field '" + field + ".indices' holds " + std::to_string(index) +
                 ", expected object coordinates 9..29";
      throw std::invalid_argument(message);
    }
  }
  subtask.goal = requireVector(node, "goal", file + " (" + field + ")",
                               static_cast<int>(subtask.indices.size()));
  return subtask;
}

}  // namespace

double KitchenSubtask::distance(const Eigen::VectorXd& coordinates) const {
  double squared = 0.0;
  for (size_t k = 0; k < indices.size(); ++k) {
    const double error = coordinates[indices[k]] - goal[static_cast<Eigen::Index>(k)];
    squared += error * error;
  }
  return std::sqrt(squared);
}

bool KitchenSpec::subtaskSatisfied(const std::string& name,
                                   const Eigen::VectorXd& coordinates) const {
  return subtask(name).distance(coordinates) < bonus_threshold;
}

Eigen::VectorXd KitchenSpec::goalCoordinates(const std::string& task_set) const {
  Eigen::VectorXd goal = Eigen::VectorXd::Zero(kCoordinates);
  for (const auto& name : taskSet(task_set).subtasks) {
    const KitchenSubtask& target = subtask(name);
    for (size_t k = 0; k < target.indices.size(); ++k) {
      goal[target.indices[k]] = target.goal[static_cast<Eigen::Index>(k)];
    }
  }
  return goal;
}

const KitchenSubtask& KitchenSpec::subtask(const std::string& name) const {
  for (const auto& candidate : subtasks) {
    if (candidate.name == name) return candidate;
  }
  throw std::invalid_argument("subtask: unknown kitchen subtask '" + name + "', expected one of " +
                              joinNames(subtasks));
}

const KitchenTaskSet& KitchenSpec::taskSet(const std::string& name) const {
  for (const auto& candidate : task_sets) {
    if (candidate.name == name) return candidate;
  }
  throw std::invalid_argument("task: unknown kitchen task set '" + name + "', expected one of " +
                              joinNames(task_sets));
}

std::vector<std::string> KitchenSpec::taskSetNames() const {
  std::vector<std::string> names;
  for (const auto& set : task_sets) names.push_back(set.name);
  return names;
}

std::string defaultKitchenSceneDir() { return HMD_SIM_KITCHEN_SCENE_DIR; }

std::vector<std::string> kitchenScenes(const std::string& dir) { return yamlFileStems(dir); }

KitchenSpec loadKitchenSpec(const std::string& name, const std::string& dir) {
  const std::string file = sceneFilePath(name, dir);
  const YAML::Node root = loadYamlFile(file);
  KitchenSpec spec;
  spec.name = requireSceneName(root, name, file);
  spec.model_file = requireSiblingFile(root, "model", file);
  spec.frame_skip = requireYamlField<int>(root, "frame_skip", file);
  spec.episode_steps = requireYamlField<int>(root, "episode_steps", file);
  spec.robot_dofs = requireYamlField<int>(root, "robot_dofs", file);
  if (spec.frame_skip < 1 || spec.episode_steps < 1) {
    throw std::invalid_argument(file + ": fields 'frame_skip' and 'episode_steps' must be >= 1");
  }
  if (spec.robot_dofs != 9) {
    throw std::invalid_argument(file + ": field 'robot_dofs' must be 9 (7 arm joints, 2 fingers)");
  }
  spec.init_qpos = requireVector(root, "init_qpos", file, KitchenSpec::kCoordinates);
  spec.action_scale = requireYamlField<double>(root, "action_scale", file);
  spec.velocity_limit = requireYamlField<double>(root, "velocity_limit", file);
  if (!(spec.action_scale > 0.0) || !(spec.velocity_limit > 0.0) ||
      !std::isfinite(spec.action_scale) || !std::isfinite(spec.velocity_limit)) {
    throw std::invalid_argument(file +
                                ": fields 'action_scale' and 'velocity_limit' must be positive");
  }
  const auto bounds =
      requireYamlField<std::vector<std::vector<double>>>(root, "position_bounds", file);
  if (static_cast<int>(bounds.size()) != spec.robot_dofs) {
    throw std::invalid_argument(file +
                                ": field 'position_bounds' must have one [low, high] per "
                                "robot joint (9)");
  }
  for (const auto& bound : bounds) {
    if (bound.size() != 2 || !(bound[0] <= bound[1])) {
      throw std::invalid_argument(file +
                                  ": field 'position_bounds' entries must be [low, high], low <= "
                                  "high");
    }
    spec.position_bounds.emplace_back(bound[0], bound[1]);
  }
  spec.observation_noise = requireYamlField<bool>(root, "observation_noise", file);
  spec.robot_noise = requireVector(root, "robot_noise", file, spec.robot_dofs);
  spec.object_noise =
      requireVector(root, "object_noise", file, KitchenSpec::kCoordinates - spec.robot_dofs);
  if ((spec.robot_noise.array() < 0.0).any() || (spec.object_noise.array() < 0.0).any()) {
    throw std::invalid_argument(file + ": fields 'robot_noise'/'object_noise' must be >= 0");
  }
  spec.bonus_threshold = requireYamlField<double>(root, "bonus_threshold", file);
  if (!(spec.bonus_threshold > 0.0)) {
    throw std::invalid_argument(file + ": field 'bonus_threshold' must be positive");
  }

  const YAML::Node subtasks = root["subtasks"];
  if (!subtasks || !subtasks.IsMap() || subtasks.size() == 0) {
    throw std::invalid_argument(file +
                                ": field 'subtasks' must map subtask names to "
                                "{indices, goal}");
  }
  for (const auto& entry : subtasks) {
    spec.subtasks.push_back(parseSubtask(entry.first.as<std::string>(), entry.second, file));
  }

  const YAML::Node task_sets = root["task_sets"];
  if (!task_sets || !task_sets.IsSequence() || task_sets.size() == 0) {
    throw std::invalid_argument(file + ": field 'task_sets' must list {name, subtasks}");
  }
  std::set<std::string> seen;
  for (const auto& node : task_sets) {
    KitchenTaskSet set;
    set.name = requireYamlField<std::string>(node, "name", file + " (task_sets)");
    set.subtasks = requireYamlField<std::vector<std::string>>(
        node, "subtasks", file + " (task_sets." + set.name + ")");
    if (set.subtasks.empty() || !seen.insert(set.name).second) {
      throw std::invalid_argument(file + ": task set '" + set.name +
                                  "' must be named once and list at least one subtask");
    }
    for (const auto& subtask : set.subtasks) {
      try {
        spec.subtask(subtask);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(file + ": task_sets." + set.name + ": " + e.what());
      }
    }
    spec.task_sets.push_back(set);
  }
  spec.reference = {requireYamlField<double>(root, "ref_min_score", file),
                    requireYamlField<double>(root, "ref_max_score", file)};
  if (!(spec.reference.min < spec.reference.max)) {
    throw std::invalid_argument(file + ": fields 'ref_min_score' < 'ref_max_score' must hold");
  }
  spec.reference_source = requireYamlField<std::string>(root, "ref_source", file);
  return spec;
}

}  // namespace hmd_sim
