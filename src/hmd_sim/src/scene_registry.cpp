#include "hmd_sim/scene_registry.h"

#include <algorithm>
#include <stdexcept>

#include "hmd_sim/scenes/kitchen/kitchen_adapter.h"
#include "hmd_sim/scenes/kitchen/kitchen_env.h"
#include "hmd_sim/scenes/locomotion/locomotion_adapter.h"
#include "hmd_sim/scenes/locomotion/locomotion_env.h"
#include "hmd_sim/scenes/maze2d/maze2d_adapter.h"
#include "hmd_sim/scenes/maze2d/maze2d_env.h"

namespace hmd_sim {
namespace {

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

[[noreturn]] void throwUnknown(const std::string& scene) {
  std::string known;
  for (const auto& name : knownSceneNames()) known += (known.empty() ? "" : ", ") + name;
  throw std::invalid_argument("unknown scene '" + scene + "': expected one of " + known);
}

}  // namespace

std::vector<std::string> knownSceneNames() {
  std::vector<std::string> names = maze2dScenes();
  for (const auto& name : locomotionScenes()) names.push_back(name);
  for (const auto& name : kitchenScenes()) names.push_back(name);
  return names;
}

std::string sceneFamily(const std::string& scene) {
  if (contains(maze2dScenes(), scene)) return "maze2d";
  if (contains(locomotionScenes(), scene)) return "locomotion";
  if (contains(kitchenScenes(), scene)) return "kitchen";
  throwUnknown(scene);
}

std::unique_ptr<MujocoEnv> makeEnv(const std::string& scene) {
  const std::string family = sceneFamily(scene);
  if (family == "maze2d") return std::make_unique<Maze2dEnv>(scene);
  if (family == "kitchen") return std::make_unique<KitchenEnv>(scene);
  return std::make_unique<LocomotionEnv>(scene);
}

std::shared_ptr<const SceneAdapter> makeSceneAdapter(const std::string& scene) {
  const std::string family = sceneFamily(scene);
  if (family == "maze2d") return std::make_shared<Maze2dAdapter>(loadMaze2dSpec(scene));
  if (family == "kitchen") return std::make_shared<KitchenAdapter>(loadKitchenSpec(scene));
  return std::make_shared<LocomotionAdapter>(loadLocomotionSpec(scene));
}

}  // namespace hmd_sim
