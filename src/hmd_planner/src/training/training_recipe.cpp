#include "hmd_planner/training/training_recipe.h"

#include "hmd_planner/planning/model_files.h"
#include "hmd_planner/training/value_objective.h"

namespace hmd_planner {

namespace {

// A level's own bags, normalised as the recipe's dataset is: the planner keeps one normaliser.
std::shared_ptr<const TrajectoryDataset> levelData(const LevelWindow& level,
                                                   const TrajectoryDataset& dataset,
                                                   const std::string& at) {
  try {
    return std::make_shared<const TrajectoryDataset>(TrajectoryDataset::readBags(level.data_bags),
                                                     dataset.normalizer());
  } catch (const std::exception& e) {
    throw ModelError(at + ": field 'datasets': " + e.what());
  }
}

}  // namespace

TrainingRecipe loadTrainingRecipe(const std::string& path) {
  const YAML::Node root = loadYamlFile(path);
  TrainingRecipe recipe;
  recipe.kind = requireField<std::string>(root, "kind", path);
  if (recipe.kind != "diffusion" && recipe.kind != "inverse_dynamics" && recipe.kind != "reward" &&
      recipe.kind != "depth" && recipe.kind != "value") {
    throw ModelError(path + ": field 'kind' is '" + recipe.kind +
                     "', expected diffusion, inverse_dynamics, reward, depth or value");
  }
  recipe.out = requireField<std::string>(root, "out", path);
  recipe.datasets = requireField<std::vector<std::string>>(root, "datasets", path);
  if (recipe.datasets.empty()) throw ModelError(path + ": field 'datasets' is empty");
  try {
    recipe.normalizer =
        Normalizer::parseKind(optionalField<std::string>(root, "normalizer", "limits", path));
  } catch (const std::invalid_argument& e) {
    throw ModelError(path + ": field 'normalizer': " + e.what());
  }
  const auto trajectories = optionalField<std::string>(root, "trajectories", "as_recorded", path);
  if (trajectories != "as_recorded" && trajectories != "joined") {
    throw ModelError(path + ": field 'trajectories' is '" + trajectories +
                     "', expected as_recorded or joined (legs that continue one another as one)");
  }
  recipe.join_trajectories = trajectories == "joined";
  recipe.network = root["network"] ? root["network"] : YAML::Node(YAML::NodeType::Map);
  recipe.trainer = parseTrainerConfig(root["trainer"], path + ": trainer");
  if (const YAML::Node v = root["validity"]) {
    if (recipe.kind != "diffusion") {
      throw ModelError(path + ": field 'validity' applies to kind diffusion only");
    }
    const std::string at = path + ": validity";
    PlanValidityConfig c;
    c.layout.strides = requireField<std::vector<int>>(v, "strides", at);
    c.layout.top_intervals = requireField<int>(v, "top_intervals", at);
    c.layout.window = requireField<int>(v, "window", at);
    c.pairs = optionalField<int>(v, "pairs", c.pairs, at);
    c.seed = optionalField<uint64_t>(v, "seed", c.seed, at);
    c.steps = optionalField<int>(v, "steps", c.steps, at);
    try {
      c.validate();
    } catch (const std::invalid_argument& e) {
      throw ModelError(at + ": " + e.what());
    }
    recipe.validity = c;
  }
  return recipe;
}

std::unique_ptr<TrainingObjective> makeObjective(const TrainingRecipe& recipe,
                                                 const TrajectoryDataset& dataset,
                                                 const std::string& where) {
  const YAML::Node& network = recipe.network;
  if (recipe.kind == "depth") {
    const auto hidden =
        optionalField<std::vector<int>>(network, "hidden", std::vector<int>{256, 256}, where);
    try {
      return std::make_unique<DepthObjective>(
          dataset, requireField<std::vector<int>>(network, "level_spans", where), hidden,
          recipe.trainer.seed);
    } catch (const std::invalid_argument& e) {
      throw ModelError(where + ": " + e.what());
    }
  }
  if (recipe.kind == "value") {
    YAML::Node value_node = network["value"] ? YAML::Clone(network["value"]) : YAML::Node();
    if (!value_node.IsMap() && value_node.IsDefined() && !value_node.IsNull()) {
      throw ModelError(where + ": field 'network.value' must be a map");
    }
    if (!value_node["transition_dim"]) {
      // A mistyped include_actions is named by parseValueConfig below.
      const bool actions =
          optionalField<bool>(value_node, "include_actions", true, where + ": network.value");
      value_node["transition_dim"] = (actions ? dataset.actionDim() : 0) + dataset.obsDim();
    }
    const ValueConfig value = parseValueConfig(value_node, where + ": network.value");
    ValueTargetConfig targets;
    targets.discount = optionalField<double>(network, "discount", targets.discount, where);
    targets.termination_penalty =
        optionalField<double>(network, "termination_penalty", targets.termination_penalty, where);
    targets.return_horizon =
        optionalField<int>(network, "return_horizon", targets.return_horizon, where);
    try {
      targets.reward = parseRewardTarget(
          optionalField<std::string>(network, "reward", rewardTargetName(targets.reward), where));
    } catch (const std::invalid_argument& e) {
      throw ModelError(where + ": network: " + e.what());
    }
    const YAML::Node diffusion = network["diffusion"];
    const int n_steps =
        diffusion ? optionalField<int>(diffusion, "n_steps", 20, where + ": network.diffusion")
                  : 20;
    try {
      return std::make_unique<ValueObjective>(dataset, value, n_steps, targets,
                                              recipe.trainer.seed);
    } catch (const std::invalid_argument& e) {
      throw ModelError(where + ": " + e.what());
    }
  }
  if (recipe.kind != "diffusion") {
    const auto hidden =
        optionalField<std::vector<int>>(network, "hidden", std::vector<int>{256, 256}, where);
    const auto head = recipe.kind == "reward" ? HeadObjective::Head::kReward
                                              : HeadObjective::Head::kInverseDynamics;
    return std::make_unique<HeadObjective>(dataset, head, hidden, recipe.trainer.seed);
  }
  const YAML::Node levels = network["levels"];
  if (!levels || !levels.IsSequence() || levels.size() == 0) {
    throw ModelError(where + ": field 'network.levels' must be a non-empty list");
  }
  std::vector<LevelWindow> windows;
  for (size_t i = 0; i < levels.size(); ++i) {
    const std::string at = where + ": network.levels[" + std::to_string(i) + "]";
    windows.push_back(
        {optionalField<int>(levels[i], "level", 0, at),
         parseWindowSpec(levels[i]["window"], at + ".window"),
         optionalField<std::vector<std::vector<int>>>(levels[i], "conditions", {}, at)});
    windows.back().data_bags =
        optionalField<std::vector<std::string>>(levels[i], "datasets", {}, at);
    if (levels[i]["datasets"] && windows.back().data_bags.empty()) {
      throw ModelError(at +
                       ": field 'datasets' is empty: list the level's bags, or leave it out "
                       "to draw from the recipe's datasets");
    }
    if (!windows.back().data_bags.empty()) {
      windows.back().data = levelData(windows.back(), dataset, at);
    }
  }
  const WindowSpec& first = windows.front().window;
  YAML::Node unet_node = network["unet"] ? YAML::Clone(network["unet"]) : YAML::Node();
  if (!unet_node["transition_dim"]) {
    unet_node["transition_dim"] = first.channels(dataset.actionDim(), dataset.obsDim());
  }
  YAML::Node diffusion_node =
      network["diffusion"] ? YAML::Clone(network["diffusion"]) : YAML::Node();
  if (!diffusion_node["action_dim"]) {
    diffusion_node["action_dim"] = first.include_actions ? dataset.actionDim() : 0;
  }
  if (!diffusion_node["n_steps"]) diffusion_node["n_steps"] = 256;
  const UNetConfig unet = parseUNetConfig(unet_node, where + ": network.unet");
  const DiffusionConfig diffusion =
      parseDiffusionConfig(diffusion_node, where + ": network.diffusion");
  ConditionMode condition = ConditionMode::kStartGoal;
  try {
    condition =
        parseConditionMode(optionalField<std::string>(network, "condition", "start_goal", where));
  } catch (const std::invalid_argument& e) {
    throw ModelError(where + ": field 'network.condition': " + e.what());
  }
  const auto level_batches = optionalField<std::string>(network, "level_batches", "single", where);
  if (level_batches != "single" && level_batches != "mixed") {
    throw ModelError(where + ": field 'network.level_batches' is '" + level_batches +
                     "', expected single (one level per batch) or mixed (every level in every "
                     "batch)");
  }
  try {
    return std::make_unique<DiffusionObjective>(dataset, unet, diffusion, windows, condition,
                                                recipe.trainer.seed, level_batches == "mixed");
  } catch (const std::invalid_argument& e) {
    throw ModelError(where + ": " + e.what());
  }
}

}  // namespace hmd_planner
