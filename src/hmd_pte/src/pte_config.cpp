#include "hmd_pte/pte_config.h"

#include <stdexcept>

namespace hmd_pte {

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
  out << YAML::Key << "sampler" << YAML::Value << config.stitch.sampler;
  out << YAML::Key << "steps" << YAML::Value << config.stitch.steps;
  out << YAML::Key << "batch" << YAML::Value << config.stitch.batch;
  out << YAML::EndMap;
}

}  // namespace hmd_pte
