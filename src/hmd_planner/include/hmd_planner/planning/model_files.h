#pragma once

#include <torch/torch.h>
#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <string>

#include "hmd_planner/diffusion/gaussian_diffusion.h"
#include "hmd_planner/diffusion/mlp_heads.h"
#include "hmd_planner/guidance/value_function.h"
#include "hmd_planner/training/trajectory_dataset.h"
#include "hmd_sim/text_file.h"

namespace hmd_planner {

//! A model directory or file that is missing, corrupt or does not match; names file and field.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! Writes every parameter and buffer by name, atomically (temporary file, then rename).
void saveWeights(torch::nn::Module& module, const std::string& path);
//! Loads weights written by saveWeights into a module of the same architecture; a missing,
//! truncated or mismatched file throws ModelError naming the file and the tensor.
void loadWeights(torch::nn::Module& module, const std::string& path);

// Model directories' text files (config, logs, planner.yaml) are written with hmd_sim's atomic
// writer.
using hmd_sim::writeTextAtomically;

//! Parses a YAML file; ModelError names the file when it is missing or malformed.
YAML::Node loadYamlFile(const std::string& path);

//! Reads node[field] as T; ModelError "<where>: field '<field>' ..." when missing or mistyped.
template <typename T>
T requireField(const YAML::Node& node, const std::string& field, const std::string& where) {
  const YAML::Node value = node[field];
  if (!value) throw ModelError(where + ": missing field '" + field + "'");
  try {
    return value.as<T>();
  } catch (const YAML::Exception&) {
    throw ModelError(where + ": field '" + field + "' has the wrong type");
  }
}
template <typename T>
T optionalField(const YAML::Node& node, const std::string& field, const T& fallback,
                const std::string& where) {
  return node[field] ? requireField<T>(node, field, where) : fallback;
}

void emitConfig(YAML::Emitter& out, const UNetConfig& config);
void emitConfig(YAML::Emitter& out, const DiffusionConfig& config);
void emitConfig(YAML::Emitter& out, const WindowSpec& spec);
void emitConfig(YAML::Emitter& out, const MlpConfig& config);
void emitConfig(YAML::Emitter& out, const ValueConfig& config);
UNetConfig parseUNetConfig(const YAML::Node& node, const std::string& where);
DiffusionConfig parseDiffusionConfig(const YAML::Node& node, const std::string& where);
WindowSpec parseWindowSpec(const YAML::Node& node, const std::string& where);
MlpConfig parseMlpConfig(const YAML::Node& node, const std::string& where);
ValueConfig parseValueConfig(const YAML::Node& node, const std::string& where);

}  // namespace hmd_planner
