#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "hmd_sim/normalized_score.h"

namespace hmd_sim {

//! One of the kitchen's seven subtasks: done when the object coordinates qpos[indices] lie
//! within the bonus threshold of `goal` (D4RL's OBS_ELEMENT_INDICES / OBS_ELEMENT_GOALS).
struct KitchenSubtask {
  std::string name;          //!< microwave, kettle, light_switch, slide_cabinet, ...
  std::vector<int> indices;  //!< into the 30 simulator coordinates (robot 0-8, objects 9-29)
  Eigen::VectorXd goal;

  //! ‖coordinates[indices] − goal‖; `coordinates` holds at least the 30 simulator coordinates (an
  //! observation does).
  double distance(const Eigen::VectorXd& coordinates) const;
};

//! The subtasks one episode is scored on (D4RL: partial and complete share one set, mixed has
//! the bottom burner instead of the slide cabinet).
struct KitchenTaskSet {
  std::string name;
  std::vector<std::string> subtasks;
};

//! Everything the kitchen scene file (models/kitchen/kitchen.yaml) says.
struct KitchenSpec {
  static constexpr int kCoordinates = 30;  //!< qpos: 9 robot + 21 object coordinates

  std::string name;
  std::string model_file;  //!< absolute path of the MJCF
  int frame_skip = 40;
  int episode_steps = 280;
  int robot_dofs = 9;
  Eigen::VectorXd init_qpos;
  double action_scale = 2.0;
  double velocity_limit = 10.0;
  std::vector<std::pair<double, double>> position_bounds;  //!< one per robot joint
  bool observation_noise = true;
  Eigen::VectorXd robot_noise;   //!< uniform +- amplitude per robot joint
  Eigen::VectorXd object_noise;  //!< uniform +- amplitude per object coordinate
  double bonus_threshold = 0.3;
  std::vector<KitchenSubtask> subtasks;
  std::vector<KitchenTaskSet> task_sets;  //!< the first is the default
  ReferenceScores reference;
  std::string reference_source;

  //! The subtask of that name; throws std::invalid_argument listing the known ones.
  const KitchenSubtask& subtask(const std::string& name) const;
  //! The task set of that name; throws std::invalid_argument naming `task` and listing the
  //! known sets.
  const KitchenTaskSet& taskSet(const std::string& name) const;
  std::vector<std::string> taskSetNames() const;
  //! Whether `subtask` lies within the bonus threshold of its goal in these coordinates (at
  //! least 30 values; an observation's first 30 are the coordinates).
  bool subtaskSatisfied(const std::string& subtask, const Eigen::VectorXd& coordinates) const;
  //! The goal part of an observation for a task set (30 values: zeros except its subtasks').
  Eigen::VectorXd goalCoordinates(const std::string& task_set) const;
};

//! Directory of the shipped kitchen scene file.
std::string defaultKitchenSceneDir();
//! Names of the kitchen scenes in `dir` (the shipped one: kitchen).
std::vector<std::string> kitchenScenes(const std::string& dir = defaultKitchenSceneDir());
//! Loads `<dir>/<name>.yaml`. Throws std::invalid_argument for an unknown scene and for any
//! missing or malformed field, naming the file and the field.
KitchenSpec loadKitchenSpec(const std::string& name,
                            const std::string& dir = defaultKitchenSceneDir());

}  // namespace hmd_sim
