#include <filesystem>

#include "hmd_planner/planning/model_files.h"
#include "hmd_planner/planning/recursive_planner.h"
#include "hmd_sim/scene_registry.h"

namespace hmd_planner {
namespace {

std::optional<HeadModel> optionalHead(const YAML::Node& root, const std::string& field,
                                      const std::string& kind, const std::string& dir,
                                      const std::string& file) {
  if (!root[field]) return std::nullopt;
  return loadHeadModel(dir + "/" + requireField<std::string>(root, field, file), kind);
}

// Every component must have been trained on the planner's scene.
void requireScene(const ModelHeader& header, const std::string& scene, const std::string& file) {
  if (header.scene != scene) {
    throw ModelError(file + ": component " + header.dir + " was trained on '" + header.scene +
                     "', the planner is for '" + scene + "'");
  }
}

}  // namespace

std::unique_ptr<Planner> loadPlanner(const std::string& dir,
                                     std::optional<InferencePath> inference) {
  const std::string file = dir + "/planner.yaml";
  const YAML::Node root = loadYamlFile(file);
  const std::string format = requireField<std::string>(root, "format", file);
  if (format != "hmd_planner/1") {
    throw ModelError(file + ": field 'format' is '" + format + "', expected 'hmd_planner/1'");
  }
  const std::string kind = requireField<std::string>(root, "kind", file);
  const std::string scene_name = requireField<std::string>(root, "scene", file);
  std::shared_ptr<const hmd_sim::SceneAdapter> scene;
  try {
    scene = hmd_sim::makeSceneAdapter(scene_name);
  } catch (const std::invalid_argument& e) {
    throw ModelError(file + ": field 'scene': " + e.what());
  }
  SamplerSettings defaults;
  defaults.sampler = optionalField<std::string>(root, "sampler", defaults.sampler, file);
  defaults.steps = optionalField<int>(root, "steps", defaults.steps, file);
  defaults.eta = optionalField<double>(root, "eta", defaults.eta, file);
  if (defaults.sampler != "ddim" && defaults.sampler != "ddpm") {
    throw ModelError(file + ": field 'sampler' must be ddim or ddpm");
  }
  if (!(defaults.eta >= 0.0 && defaults.eta <= 1.0)) {
    throw ModelError(file + ": field 'eta' must be in [0, 1]");
  }
  const int candidates = optionalField<int>(root, "candidates", 1, file);
  if (candidates < 1 || candidates > 256) {
    throw ModelError(file + ": field 'candidates' must be in [1, 256]");
  }
  if (!inference) {
    const std::string text =
        optionalField<std::string>(root, "inference", std::string("auto"), file);
    try {
      inference = parseInferencePath(text, file);
    } catch (const std::invalid_argument&) {
      throw ModelError(file + ": field 'inference' is '" + text +
                       "', expected auto, eager or lean");
    }
  }
  auto model = [&](const std::string& field) {
    DiffusionModel m =
        loadDiffusionModel(dir + "/" + requireField<std::string>(root, field, file), *inference);
    requireScene(m.header, scene_name, file);
    return m;
  };
  try {
    std::optional<HeadModel> inverse_dynamics =
        optionalHead(root, "inverse_dynamics", "inverse_dynamics", dir, file);
    if (inverse_dynamics) requireScene(inverse_dynamics->header, scene_name, file);
    // Return-maximising planners (locomotion) name a value head and its guidance settings.
    auto value = [&] {
      std::optional<ValueModel> v;
      if (root["value"]) {
        v = loadValueModel(dir + "/" + requireField<std::string>(root, "value", file), *inference);
        requireScene(v->header, scene_name, file);
      }
      return v;
    };
    GuideSettings guide;
    if (const YAML::Node g = root["guide"]) {
      const std::string at = file + ": guide";
      guide.scale = optionalField<double>(g, "scale", guide.scale, at);
      guide.n_guide_steps = optionalField<int>(g, "n_guide_steps", guide.n_guide_steps, at);
      guide.t_stopgrad = optionalField<int>(g, "t_stopgrad", guide.t_stopgrad, at);
      guide.scale_grad_by_std =
          optionalField<bool>(g, "scale_grad_by_std", guide.scale_grad_by_std, at);
    }
    if (kind == "diffuser") {
      return std::make_unique<FlatPlanner>(scene, model("diffusion"), defaults, candidates, value(),
                                           guide, std::move(inverse_dynamics));
    }
    if (kind == "hd") {
      return std::make_unique<HierarchicalPlanner>(
          scene, model("high"), model("low"), std::move(inverse_dynamics),
          requireField<int>(root, "jump", file), requireField<int>(root, "top_intervals", file),
          defaults, candidates, value(), guide);
    }
    if (kind == "hmd") {
      LevelLayout layout;
      layout.strides = requireField<std::vector<int>>(root, "strides", file);
      layout.top_intervals = requireField<int>(root, "top_intervals", file);
      layout.window = requireField<int>(root, "window", file);
      layout.goal_intervals =
          optionalField<std::vector<int>>(root, "goal_intervals", layout.goal_intervals, file);
      layout.goal_interval_slack =
          optionalField<double>(root, "goal_interval_slack", layout.goal_interval_slack, file);
      layout.escalate_infeasible =
          optionalField<bool>(root, "escalate_infeasible", layout.escalate_infeasible, file);
      return std::make_unique<RecursivePlanner>(
          scene, model("diffusion"), optionalHead(root, "depth", "depth", dir, file),
          std::move(inverse_dynamics), layout, defaults, candidates, value(), guide);
    }
  } catch (const std::invalid_argument& e) {
    throw ModelError(file + ": " + e.what());
  }
  throw ModelError(file + ": field 'kind' is '" + kind + "', expected diffuser, hd or hmd");
}

}  // namespace hmd_planner
