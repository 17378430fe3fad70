#include "hmd_planner/planning/model_files.h"

#include <filesystem>

namespace hmd_planner {
namespace {

std::string shapeText(const torch::Tensor& t) {
  std::string out = "[";
  for (int64_t i = 0; i < t.dim(); ++i) out += (i ? ", " : "") + std::to_string(t.size(i));
  return out + "]";
}

// A field as an object of its own, so nested errors read "<file>: <section>: field '...'".
YAML::Node requireSection(const YAML::Node& node, const std::string& where) {
  if (!node || !node.IsMap()) throw ModelError(where + ": expected a map");
  return node;
}

}  // namespace

void saveWeights(torch::nn::Module& module, const std::string& path) {
  torch::serialize::OutputArchive archive;
  for (const auto& item : module.named_parameters(true)) archive.write(item.key(), item.value());
  for (const auto& item : module.named_buffers(true)) {
    archive.write(item.key(), item.value(), /*is_buffer=*/true);
  }
  const std::string tmp = path + ".tmp";
  archive.save_to(tmp);
  std::filesystem::rename(tmp, path);
}

void loadWeights(torch::nn::Module& module, const std::string& path) {
  if (!std::filesystem::exists(path)) throw ModelError(path + ": weight file is missing");
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const std::exception& e) {
    throw ModelError(path + ": not a readable LibTorch weight file (truncated or corrupt)");
  }
  torch::NoGradGuard no_grad;
  auto load = [&](const std::string& name, torch::Tensor& target, bool is_buffer) {
    torch::Tensor stored;
    bool found = false;
    try {
      found = archive.try_read(name, stored, is_buffer);
    } catch (const std::exception&) {
      found = false;
    }
    if (!found) throw ModelError(path + ": tensor '" + name + "' is missing");
    if (!stored.sizes().equals(target.sizes())) {
      throw ModelError(path + ": tensor '" + name + "' has shape " + shapeText(stored) +
                       ", the configured network expects " + shapeText(target));
    }
    target.copy_(stored);
  };
  for (auto& item : module.named_parameters(true)) load(item.key(), item.value(), false);
  for (auto& item : module.named_buffers(true)) load(item.key(), item.value(), true);
}

YAML::Node loadYamlFile(const std::string& path) {
  if (!std::filesystem::exists(path)) throw ModelError(path + ": file is missing");
  try {
    const YAML::Node node = YAML::LoadFile(path);
    if (!node.IsMap()) throw ModelError(path + ": expected a YAML map at the top level");
    return node;
  } catch (const YAML::Exception& e) {
    throw ModelError(path + ": not valid YAML (" + e.msg + ")");
  }
}

void emitConfig(YAML::Emitter& out, const UNetConfig& c) {
  out << YAML::BeginMap << YAML::Key << "transition_dim" << YAML::Value << c.transition_dim
      << YAML::Key << "base_dim" << YAML::Value << c.base_dim << YAML::Key << "dim_mults"
      << YAML::Value << YAML::Flow << c.dim_mults << YAML::Key << "kernel_size" << YAML::Value
      << c.kernel_size << YAML::Key << "num_levels" << YAML::Value << c.num_levels << YAML::EndMap;
}

void emitConfig(YAML::Emitter& out, const DiffusionConfig& c) {
  out << YAML::BeginMap << YAML::Key << "n_steps" << YAML::Value << c.n_steps << YAML::Key
      << "predict_epsilon" << YAML::Value << c.predict_epsilon << YAML::Key << "clip_denoised"
      << YAML::Value << c.clip_denoised << YAML::Key << "action_dim" << YAML::Value << c.action_dim
      << YAML::Key << "action_weight" << YAML::Value << c.action_weight << YAML::EndMap;
}

void emitConfig(YAML::Emitter& out, const WindowSpec& s) {
  out << YAML::BeginMap << YAML::Key << "horizon" << YAML::Value << s.horizon << YAML::Key
      << "stride" << YAML::Value << s.stride << YAML::Key << "include_actions" << YAML::Value
      << s.include_actions;
  // Written only where set, so that models trained without padding keep their config.yaml.
  if (s.pad_end > 0) out << YAML::Key << "pad_end" << YAML::Value << s.pad_end;
  out << YAML::EndMap;
}

void emitConfig(YAML::Emitter& out, const MlpConfig& c) {
  out << YAML::BeginMap << YAML::Key << "input_dim" << YAML::Value << c.input_dim << YAML::Key
      << "hidden" << YAML::Value << YAML::Flow << c.hidden << YAML::Key << "output_dim"
      << YAML::Value << c.output_dim << YAML::EndMap;
}

void emitConfig(YAML::Emitter& out, const ValueConfig& c) {
  out << YAML::BeginMap << YAML::Key << "transition_dim" << YAML::Value << c.transition_dim
      << YAML::Key << "horizon" << YAML::Value << c.horizon << YAML::Key << "base_dim"
      << YAML::Value << c.base_dim << YAML::Key << "dim_mults" << YAML::Value << YAML::Flow
      << c.dim_mults << YAML::Key << "kernel_size" << YAML::Value << c.kernel_size << YAML::Key
      << "stride" << YAML::Value << c.stride << YAML::Key << "include_actions" << YAML::Value
      << c.include_actions << YAML::EndMap;
}

UNetConfig parseUNetConfig(const YAML::Node& node, const std::string& where) {
  requireSection(node, where);
  UNetConfig c;
  c.transition_dim = requireField<int>(node, "transition_dim", where);
  c.base_dim = optionalField<int>(node, "base_dim", c.base_dim, where);
  c.dim_mults = optionalField<std::vector<int>>(node, "dim_mults", c.dim_mults, where);
  c.kernel_size = optionalField<int>(node, "kernel_size", c.kernel_size, where);
  c.num_levels = optionalField<int>(node, "num_levels", c.num_levels, where);
  if (c.transition_dim <= 0) throw ModelError(where + ": field 'transition_dim' must be > 0");
  if (c.base_dim <= 0 || c.base_dim % 8 != 0) {
    throw ModelError(where + ": field 'base_dim' must be a positive multiple of 8");
  }
  if (c.dim_mults.empty()) throw ModelError(where + ": field 'dim_mults' must not be empty");
  for (int m : c.dim_mults) {
    if (m <= 0) throw ModelError(where + ": field 'dim_mults' entries must be positive");
  }
  if (c.kernel_size <= 0 || c.kernel_size % 2 == 0) {
    throw ModelError(where + ": field 'kernel_size' must be a positive odd number");
  }
  if (c.num_levels < 0) throw ModelError(where + ": field 'num_levels' must be >= 0");
  return c;
}

DiffusionConfig parseDiffusionConfig(const YAML::Node& node, const std::string& where) {
  requireSection(node, where);
  DiffusionConfig c;
  c.n_steps = requireField<int>(node, "n_steps", where);
  c.predict_epsilon = optionalField<bool>(node, "predict_epsilon", c.predict_epsilon, where);
  c.clip_denoised = optionalField<bool>(node, "clip_denoised", c.clip_denoised, where);
  c.action_dim = optionalField<int>(node, "action_dim", c.action_dim, where);
  c.action_weight = optionalField<double>(node, "action_weight", c.action_weight, where);
  if (c.n_steps < 1 || c.n_steps > 10000) {
    throw ModelError(where + ": field 'n_steps' must be in [1, 10000]");
  }
  if (c.action_dim < 0) throw ModelError(where + ": field 'action_dim' must be >= 0");
  return c;
}

WindowSpec parseWindowSpec(const YAML::Node& node, const std::string& where) {
  requireSection(node, where);
  WindowSpec s;
  s.horizon = requireField<int>(node, "horizon", where);
  s.stride = optionalField<int>(node, "stride", s.stride, where);
  s.include_actions = optionalField<bool>(node, "include_actions", s.include_actions, where);
  s.pad_end = optionalField<int>(node, "pad_end", s.pad_end, where);
  if (const std::string error = s.validationError(); !error.empty()) {
    throw ModelError(where + ": " + error);
  }
  return s;
}

MlpConfig parseMlpConfig(const YAML::Node& node, const std::string& where) {
  requireSection(node, where);
  MlpConfig c;
  c.input_dim = requireField<int>(node, "input_dim", where);
  c.hidden = optionalField<std::vector<int>>(node, "hidden", c.hidden, where);
  c.output_dim = requireField<int>(node, "output_dim", where);
  if (c.input_dim <= 0 || c.output_dim <= 0) {
    throw ModelError(where + ": fields 'input_dim' and 'output_dim' must be positive");
  }
  return c;
}

ValueConfig parseValueConfig(const YAML::Node& node, const std::string& where) {
  requireSection(node, where);
  ValueConfig c;
  c.transition_dim = requireField<int>(node, "transition_dim", where);
  c.horizon = requireField<int>(node, "horizon", where);
  c.base_dim = optionalField<int>(node, "base_dim", c.base_dim, where);
  c.dim_mults = optionalField<std::vector<int>>(node, "dim_mults", c.dim_mults, where);
  c.kernel_size = optionalField<int>(node, "kernel_size", c.kernel_size, where);
  // Heads written before these fields existed score dense windows of actions and observations.
  c.stride = optionalField<int>(node, "stride", c.stride, where);
  c.include_actions = optionalField<bool>(node, "include_actions", c.include_actions, where);
  if (c.transition_dim <= 0) throw ModelError(where + ": field 'transition_dim' must be > 0");
  if (c.horizon < 1) throw ModelError(where + ": field 'horizon' must be >= 1");
  if (c.stride < 1) throw ModelError(where + ": field 'stride' must be >= 1");
  if (c.base_dim <= 0 || c.base_dim % 8 != 0) {
    throw ModelError(where + ": field 'base_dim' must be a positive multiple of 8");
  }
  if (c.dim_mults.empty()) throw ModelError(where + ": field 'dim_mults' must not be empty");
  for (int m : c.dim_mults) {
    if (m <= 0) throw ModelError(where + ": field 'dim_mults' entries must be positive");
  }
  if (c.base_dim * c.dim_mults.back() % 32 != 0) {
    throw ModelError(where + ": base_dim x the last dim_mult must be a multiple of 32");
  }
  if (c.kernel_size <= 0 || c.kernel_size % 2 == 0) {
    throw ModelError(where + ": field 'kernel_size' must be a positive odd number");
  }
  return c;
}

}  // namespace hmd_planner
