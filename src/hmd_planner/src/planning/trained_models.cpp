#include "hmd_planner/planning/trained_models.h"

#include <c10/core/InferenceMode.h>

#include "hmd_planner/planning/model_files.h"
#include "hmd_planner/planning/planner.h"

namespace hmd_planner {
namespace {

ModelHeader loadHeader(const std::string& dir, const YAML::Node& root, const std::string& file,
                       const std::string& expected_kind) {
  ModelHeader h;
  h.dir = dir;
  const std::string format = requireField<std::string>(root, "format", file);
  if (format != "hmd_model/1") {
    throw ModelError(file + ": field 'format' is '" + format + "', expected 'hmd_model/1'");
  }
  h.kind = requireField<std::string>(root, "kind", file);
  if (h.kind != expected_kind) {
    throw ModelError(file + ": field 'kind' is '" + h.kind + "', expected '" + expected_kind + "'");
  }
  h.scene = requireField<std::string>(root, "scene", file);
  h.obs_dim = requireField<int>(root, "obs_dim", file);
  h.action_dim = requireField<int>(root, "action_dim", file);
  if (h.obs_dim <= 0 || h.action_dim <= 0) {
    throw ModelError(file + ": fields 'obs_dim' and 'action_dim' must be positive");
  }
  try {
    h.normalizer = Normalizer::load(root["normalizer"], file);
  } catch (const std::invalid_argument& e) {
    throw ModelError(e.what());
  }
  if (h.normalizer.dim() != h.obs_dim + h.action_dim) {
    throw ModelError(
        file + ": field 'normalizer' covers " + std::to_string(h.normalizer.dim()) +
        " columns, expected action_dim + obs_dim = " + std::to_string(h.obs_dim + h.action_dim));
  }
  return h;
}

YAML::Node requireMap(const YAML::Node& node, const std::string& field, const std::string& file) {
  const YAML::Node child = node[field];
  if (!child || !child.IsMap()) throw ModelError(file + ": missing map '" + field + "'");
  return child;
}

}  // namespace

DiffusionModel loadDiffusionModel(const std::string& dir, InferencePath inference) {
  const std::string file = dir + "/config.yaml";
  const YAML::Node root = loadYamlFile(file);
  DiffusionModel model;
  model.header = loadHeader(dir, root, file, "diffusion");
  const YAML::Node network = requireMap(root, "network", file);
  const UNetConfig unet =
      parseUNetConfig(requireMap(network, "unet", file), file + ": network.unet");
  const DiffusionConfig diffusion =
      parseDiffusionConfig(requireMap(network, "diffusion", file), file + ": network.diffusion");
  try {
    model.condition = parseConditionMode(requireField<std::string>(network, "condition", file));
  } catch (const std::invalid_argument& e) {
    throw ModelError(file + ": network.condition: " + e.what());
  }
  const YAML::Node levels = network["levels"];
  if (!levels || !levels.IsSequence() || levels.size() == 0) {
    throw ModelError(file + ": field 'network.levels' must be a non-empty list");
  }
  for (size_t i = 0; i < levels.size(); ++i) {
    const std::string where = file + ": network.levels[" + std::to_string(i) + "]";
    LevelWindow level;
    level.level = requireField<int>(levels[i], "level", where);
    level.window = parseWindowSpec(levels[i]["window"], where + ".window");
    level.conditions =
        optionalField<std::vector<std::vector<int>>>(levels[i], "conditions", {}, where);
    try {
      requireConditionIndices(level);
    } catch (const std::invalid_argument& e) {
      throw ModelError(where + ": " + e.what());
    }
    const int channels = level.window.channels(model.header.action_dim, model.header.obs_dim);
    if (channels != unet.transition_dim) {
      throw ModelError(where + ": windows have " + std::to_string(channels) +
                       " channels but network.unet.transition_dim is " +
                       std::to_string(unet.transition_dim));
    }
    if (level.level < 0 || level.level > unet.num_levels ||
        (level.level == 0) != (unet.num_levels == 0)) {
      throw ModelError(where +
                       ": field 'level' must be in [1, num_levels] for a level-conditioned "
                       "network and 0 otherwise");
    }
    model.levels.push_back(level);
  }
  TemporalUNet net(unet);
  loadWeights(*net, dir + "/" + requireField<std::string>(root, "weights", file));
  net->eval();
  try {
    model.diffusion = std::make_unique<GaussianDiffusion>(net, diffusion);
    model.diffusion->setInferencePath(inference);
  } catch (const std::invalid_argument& e) {
    throw ModelError(file + ": " + e.what());
  }
  return model;
}

HeadModel loadHeadModel(const std::string& dir, const std::string& expected_kind) {
  const std::string file = dir + "/config.yaml";
  const YAML::Node root = loadYamlFile(file);
  HeadModel model;
  model.header = loadHeader(dir, root, file, expected_kind);
  const YAML::Node network = requireMap(root, "network", file);
  model.mlp = Mlp(parseMlpConfig(requireMap(network, "mlp", file), file + ": network.mlp"));
  loadWeights(*model.mlp, dir + "/" + requireField<std::string>(root, "weights", file));
  model.mlp->eval();
  return model;
}

torch::Tensor ValueModel::operator()(const torch::Tensor& x_t, const torch::Tensor& t) const {
  return value.ptr()->forward(x_t, t) * target_std + target_mean;
}

torch::Tensor ValueModel::gradient(const torch::Tensor& x_t, const torch::Tensor& t) const {
  const bool use_lean = lean && (inference == InferencePath::kLean ||
                                 (inference == InferencePath::kAuto &&
                                  lean->fasterThanAutograd(x_t.dim() > 0 ? x_t.size(0) : 0)));
  if (use_lean) return lean->evaluate(x_t, t).gradient * target_std;
  // Planners sample in inference mode, whose tensors autograd cannot record: the value head
  // alone runs outside it, on a copy of x_t.
  c10::InferenceMode outside_inference(false);
  torch::AutoGradMode enable(true);
  torch::Tensor input = x_t.clone().requires_grad_(true);
  const torch::Tensor returns = (*this)(input, t);
  return torch::autograd::grad({returns.sum()}, {input})[0];
}

ValueModel loadValueModel(const std::string& dir, InferencePath inference) {
  const std::string file = dir + "/config.yaml";
  const YAML::Node root = loadYamlFile(file);
  ValueModel model;
  model.header = loadHeader(dir, root, file, "value");
  const YAML::Node network = requireMap(root, "network", file);
  const ValueConfig config =
      parseValueConfig(requireMap(network, "value", file), file + ": network.value");
  const int channels =
      (config.include_actions ? model.header.action_dim : 0) + model.header.obs_dim;
  if (config.transition_dim != channels) {
    throw ModelError(file + ": network.value.transition_dim is " +
                     std::to_string(config.transition_dim) + ", expected " +
                     (config.include_actions ? "action_dim + obs_dim" : "obs_dim") + " = " +
                     std::to_string(channels));
  }
  model.n_steps = requireField<int>(requireMap(network, "diffusion", file), "n_steps", file);
  model.targets.discount = requireField<double>(network, "discount", file);
  model.targets.termination_penalty = requireField<double>(network, "termination_penalty", file);
  // Written since fixed-horizon targets exist; older heads were trained to the trajectory's end.
  model.targets.return_horizon = optionalField<int>(network, "return_horizon", 0, file);
  try {
    // Written since reward increases exist; older heads summed the reward as recorded.
    model.targets.reward =
        parseRewardTarget(optionalField<std::string>(network, "reward", "recorded", file));
  } catch (const std::invalid_argument& e) {
    throw ModelError(file + ": network: " + e.what());
  }
  model.target_mean = requireField<double>(network, "target_mean", file);
  model.target_std = requireField<double>(network, "target_std", file);
  if (!(model.target_std > 0.0)) throw ModelError(file + ": field 'target_std' must be > 0");
  model.value = ValueFunction(config);
  loadWeights(*model.value, dir + "/" + requireField<std::string>(root, "weights", file));
  model.value->eval();
  model.inference = inference;
  if (inference != InferencePath::kEager) {
    model.lean = std::make_shared<const LeanValueGradient>(*model.value);
  }
  return model;
}

}  // namespace hmd_planner

namespace hmd_planner {

torch::Tensor rowsAsTensor(const Eigen::MatrixXd& rows) {
  // Eigen stores column-major: the transpose's buffer holds the rows in order.
  const Eigen::MatrixXd row_major = rows.transpose();
  return torch::from_blob(const_cast<double*>(row_major.data()), {rows.rows(), rows.cols()},
                          torch::kFloat64)
      .to(torch::kFloat32);
}

Eigen::MatrixXd inferActions(const HeadModel& head, const Eigen::MatrixXd& from,
                             const Eigen::MatrixXd& to) {
  const int da = head.header.action_dim;
  const int obs_dim = head.header.obs_dim;
  if (from.rows() != to.rows() || from.cols() != obs_dim || to.cols() != obs_dim) {
    throw std::invalid_argument("inverse dynamics: expected two matrices of " +
                                std::to_string(obs_dim) + " columns and equal rows, got " +
                                std::to_string(from.rows()) + " x " + std::to_string(from.cols()) +
                                " and " + std::to_string(to.rows()) + " x " +
                                std::to_string(to.cols()));
  }
  if (from.rows() == 0) return Eigen::MatrixXd(0, da);
  torch::NoGradGuard no_grad;
  const Normalizer& n = head.header.normalizer;
  const torch::Tensor pairs = torch::cat(
      {n.normalizeColumns(rowsAsTensor(from), da), n.normalizeColumns(rowsAsTensor(to), da)}, 1);
  Mlp mlp = head.mlp;  // a handle on the same module: forward is not const
  return toEigen(n.unnormalizeColumns(mlp->forward(pairs), 0));
}

Eigen::VectorXd inferRewards(const HeadModel& head, const Eigen::MatrixXd& states,
                             const Eigen::MatrixXd& actions) {
  const int da = head.header.action_dim;
  const int obs_dim = head.header.obs_dim;
  if (states.rows() != actions.rows() || states.cols() != obs_dim || actions.cols() != da) {
    throw std::invalid_argument(
        "reward: expected states of " + std::to_string(obs_dim) + " and actions of " +
        std::to_string(da) + " columns, equal rows; got " + std::to_string(states.rows()) + " x " +
        std::to_string(states.cols()) + " and " + std::to_string(actions.rows()) + " x " +
        std::to_string(actions.cols()));
  }
  if (states.rows() == 0) return Eigen::VectorXd(0);
  torch::NoGradGuard no_grad;
  const Normalizer& n = head.header.normalizer;
  const torch::Tensor inputs = torch::cat(
      {n.normalizeColumns(rowsAsTensor(states), da), n.normalizeColumns(rowsAsTensor(actions), 0)},
      1);
  Mlp mlp = head.mlp;  // a handle on the same module: forward is not const
  return toEigen(mlp->forward(inputs)).col(0);
}

}  // namespace hmd_planner
