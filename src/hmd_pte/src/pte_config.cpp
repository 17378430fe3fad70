#include "hmd_pte/pte_config.h"

#include <filesystem>
#include <set>
#include <stdexcept>

#include "hmd_planner/planning/model_files.h"

namespace hmd_pte {

namespace fs = std::filesystem;

Strategy parseStrategy(const std::string& text) {
  if (text == "linear") return Strategy::kLinear;
  if (text == "exponential") return Strategy::kExponential;
  throw std::invalid_argument("strategy '" + text + "' is unknown: expected linear or exponential");
}

std::string toString(Strategy strategy) {
  return strategy == Strategy::kLinear ? "linear" : "exponential";
}

namespace {

void require(bool ok, const std::string& field, const std::string& expected) {
  if (!ok) throw std::invalid_argument("PTE config: " + field + " must be " + expected);
}

}  // namespace

void PteConfig::validate() const {
  require(rounds >= 1 && rounds <= 100, "rounds", "in [1, 100]");
  require(stitches > 0 || transitions > 0, "stitches or transitions", "positive (a round budget)");
  require(stitches >= 0, "stitches", ">= 0");
  require(transitions >= 0, "transitions", ">= 0");
  require(max_attempts_per_stitch >= 1, "max_attempts_per_stitch", ">= 1");
  require(threads >= 1 && threads <= 64, "threads", "in [1, 64]");
  require(stitch.delta > 0.0, "delta", "> 0");
  require(stitch.candidates >= 0, "candidates", ">= 0 (0: all of T)");
  require(stitch.max_prefix >= 0, "max_prefix", ">= 0");
  require(stitch.source_context >= 1, "source_context", ">= 1");
  require(stitch.min_bridge_index >= 1, "min_bridge_index", ">= 1");
  require(stitch.max_step >= 0.0, "max_step", ">= 0 (0: derived from D0)");
  require(stitch.step_margin >= 1.0, "step_margin", ">= 1");
  require(stitch.smooth_iterations >= 0, "smooth_iterations", ">= 0");
  require(stitch.sampler == "ddim" || stitch.sampler == "ddpm", "sampler", "ddim or ddpm");
  require(stitch.steps >= 1, "steps", ">= 1");
  require(stitch.batch >= 1 && stitch.batch <= 4096, "batch", "in [1, 4096]");
}

namespace {

void requireKnownFields(const YAML::Node& node, const std::set<std::string>& known,
                        const std::string& where) {
  if (!node.IsMap()) throw hmd_planner::ModelError(where + ": expected a map of settings");
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    if (known.count(key) == 0) {
      std::string message = where;
      message += ": unknown field '";
      message += key;
      message += "', expected one of ";
      for (const auto& k : known) {
        if (k != *known.begin()) message += ", ";
        message += k;
      }
      throw hmd_planner::ModelError(message);
    }
  }
}

}  // namespace

namespace {

// A chain longer than this is a cycle or a mistake: real files extend their family's, one level.
constexpr int kMaxExtendsDepth = 8;

// The file's fields applied over `c` (its base's settings, or the defaults): what the file leaves
// out keeps the value `c` holds.
PteConfig loadPteConfigOver(const std::string& path, int depth) {
  using hmd_planner::optionalField;
  const YAML::Node root = hmd_planner::loadYamlFile(path);
  requireKnownFields(root,
                     {"extends", "strategy", "rounds", "stitches", "transitions", "seed", "threads",
                      "max_attempts_per_stitch", "stitch"},
                     path);
  PteConfig c;
  if (root["extends"]) {
    const std::string base = optionalField<std::string>(root, "extends", "", path);
    if (base.empty()) {
      throw hmd_planner::ModelError(path +
                                    ": field 'extends': expected the path of a PTE settings file");
    }
    if (depth >= kMaxExtendsDepth) {
      throw hmd_planner::ModelError(path + ": field 'extends': more than " +
                                    std::to_string(kMaxExtendsDepth) +
                                    " files deep (a file that extends itself?)");
    }
    const fs::path base_path = fs::path(base).is_absolute()
                                   ? fs::path(base)
                                   : fs::path(path).parent_path() / fs::path(base);
    if (!fs::exists(base_path)) {
      throw hmd_planner::ModelError(path + ": field 'extends': no file " + base_path.string());
    }
    c = loadPteConfigOver(base_path.string(), depth + 1);
  }
  try {
    c.strategy =
        parseStrategy(optionalField<std::string>(root, "strategy", toString(c.strategy), path));
  } catch (const std::invalid_argument& e) {
    throw hmd_planner::ModelError(path + ": field 'strategy': " + e.what());
  }
  c.rounds = optionalField(root, "rounds", c.rounds, path);
  c.transitions = optionalField(root, "transitions", c.transitions, path);
  // A budget in transitions replaces the stitch count unless the file sets both.
  c.stitches = optionalField(
      root, "stitches", root["transitions"] && c.transitions > 0 ? int64_t{0} : c.stitches, path);
  c.seed = optionalField(root, "seed", c.seed, path);
  c.threads = optionalField(root, "threads", c.threads, path);
  c.max_attempts_per_stitch =
      optionalField(root, "max_attempts_per_stitch", c.max_attempts_per_stitch, path);
  if (const YAML::Node node = root["stitch"]) {
    const std::string where = path + " (stitch)";
    requireKnownFields(
        node,
        {"delta", "candidates", "source_context", "max_prefix", "min_bridge_index", "max_step",
         "step_margin", "normalize_reach", "clip_to_observation_bounds", "clip_to_state_box",
         "check_end_states", "smooth_iterations", "sampler", "steps", "batch"},
        where);
    StitchConfig& s = c.stitch;
    s.delta = optionalField(node, "delta", s.delta, where);
    s.candidates = optionalField(node, "candidates", s.candidates, where);
    s.source_context = optionalField(node, "source_context", s.source_context, where);
    s.max_prefix = optionalField(node, "max_prefix", s.max_prefix, where);
    s.min_bridge_index = optionalField(node, "min_bridge_index", s.min_bridge_index, where);
    s.max_step = optionalField(node, "max_step", s.max_step, where);
    s.step_margin = optionalField(node, "step_margin", s.step_margin, where);
    s.normalize_reach = optionalField(node, "normalize_reach", s.normalize_reach, where);
    s.clip_to_observation_bounds =
        optionalField(node, "clip_to_observation_bounds", s.clip_to_observation_bounds, where);
    s.clip_to_state_box = optionalField(node, "clip_to_state_box", s.clip_to_state_box, where);
    s.check_end_states = optionalField(node, "check_end_states", s.check_end_states, where);
    s.smooth_iterations = optionalField(node, "smooth_iterations", s.smooth_iterations, where);
    s.sampler = optionalField(node, "sampler", s.sampler, where);
    s.steps = optionalField(node, "steps", s.steps, where);
    s.batch = optionalField(node, "batch", s.batch, where);
  }
  return c;
}

}  // namespace

PteConfig loadPteConfig(const std::string& path) {
  PteConfig c = loadPteConfigOver(path, 0);
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    throw hmd_planner::ModelError(path + ": " + e.what());
  }
  return c;
}

void emitConfig(YAML::Emitter& out, const PteConfig& config) {
  out << YAML::BeginMap;
  out << YAML::Key << "strategy" << YAML::Value << toString(config.strategy);
  out << YAML::Key << "stitches" << YAML::Value << config.stitches;
  out << YAML::Key << "transitions" << YAML::Value << config.transitions;
  out << YAML::Key << "seed" << YAML::Value << config.seed;
  out << YAML::Key << "delta" << YAML::Value << config.stitch.delta;
  out << YAML::Key << "candidates" << YAML::Value << config.stitch.candidates;
  out << YAML::Key << "source_context" << YAML::Value << config.stitch.source_context;
  out << YAML::Key << "max_prefix" << YAML::Value << config.stitch.max_prefix;
  out << YAML::Key << "min_bridge_index" << YAML::Value << config.stitch.min_bridge_index;
  out << YAML::Key << "max_step" << YAML::Value << config.stitch.max_step;
  out << YAML::Key << "smooth_iterations" << YAML::Value << config.stitch.smooth_iterations;
  // Written only when set, so that the run files of raw-unit runs stay as they were.
  if (config.stitch.normalize_reach) out << YAML::Key << "normalize_reach" << YAML::Value << true;
  if (config.stitch.clip_to_observation_bounds) {
    out << YAML::Key << "clip_to_observation_bounds" << YAML::Value << true;
  }
  if (config.stitch.clip_to_state_box) {
    out << YAML::Key << "clip_to_state_box" << YAML::Value << true;
  }
  if (!config.stitch.check_end_states) {
    out << YAML::Key << "check_end_states" << YAML::Value << false;
  }
  out << YAML::Key << "sampler" << YAML::Value << config.stitch.sampler;
  out << YAML::Key << "steps" << YAML::Value << config.stitch.steps;
  out << YAML::Key << "batch" << YAML::Value << config.stitch.batch;
  out << YAML::EndMap;
}

}  // namespace hmd_pte
