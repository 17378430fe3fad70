#include "hmd_sim/scenes/locomotion/locomotion_env.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>

#include "hmd_sim/yaml_fields.h"

namespace hmd_sim {
namespace {

std::pair<double, double> requireInterval(const YAML::Node& root, const std::string& field,
                                          const std::string& file) {
  const auto values = requireYamlField<std::vector<double>>(root, field, file);
  if (values.size() != 2 || std::isnan(values[0]) || std::isnan(values[1]) ||
      !(values[0] < values[1])) {
    throw std::invalid_argument(file + ": field '" + field +
                                "' must be [low, high] with low < high");
  }
  return {values[0], values[1]};
}

std::string format(const char* pattern, double a, double b) {
  char text[96];
  std::snprintf(text, sizeof(text), pattern, a, b);
  return text;
}

}  // namespace

std::string defaultLocomotionSceneDir() { return HMD_SIM_LOCOMOTION_SCENE_DIR; }

std::vector<std::string> locomotionScenes(const std::string& dir) { return yamlFileStems(dir); }

LocomotionSpec loadLocomotionSpec(const std::string& name, const std::string& dir) {
  const std::string file = sceneFilePath(name, dir);
  const YAML::Node root = loadYamlFile(file);
  LocomotionSpec spec;
  spec.name = requireSceneName(root, name, file);
  spec.model_file = requireSiblingFile(root, "model", file);
  spec.frame_skip = requireYamlField<int>(root, "frame_skip", file);
  spec.episode_steps = requireYamlField<int>(root, "episode_steps", file);
  spec.forward_reward_weight = requireYamlField<double>(root, "forward_reward_weight", file);
  spec.healthy_reward = requireYamlField<double>(root, "healthy_reward", file);
  spec.ctrl_cost_weight = requireYamlField<double>(root, "ctrl_cost_weight", file);
  spec.reset_noise_scale = requireYamlField<double>(root, "reset_noise_scale", file);
  spec.velocity_clip = requireYamlField<double>(root, "velocity_clip", file);
  spec.healthy_z = requireInterval(root, "healthy_z", file);
  spec.healthy_angle = requireInterval(root, "healthy_angle", file);
  spec.healthy_state_max = requireYamlField<double>(root, "healthy_state_max", file);
  spec.reference = {requireYamlField<double>(root, "ref_min_score", file),
                    requireYamlField<double>(root, "ref_max_score", file)};
  spec.reference_source = requireYamlField<std::string>(root, "ref_source", file);

  const auto positive = [&](const char* field, double value) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw std::invalid_argument(file + ": field '" + field + "' must be a positive number");
    }
  };
  const auto nonNegative = [&](const char* field, double value) {
    if (!(value >= 0.0) || !std::isfinite(value)) {
      throw std::invalid_argument(file + ": field '" + field + "' must be finite and >= 0");
    }
  };
  positive("frame_skip", spec.frame_skip);
  positive("episode_steps", spec.episode_steps);
  positive("velocity_clip", spec.velocity_clip);
  nonNegative("reset_noise_scale", spec.reset_noise_scale);
  nonNegative("ctrl_cost_weight", spec.ctrl_cost_weight);
  nonNegative("healthy_state_max", spec.healthy_state_max);
  if (!std::isfinite(spec.forward_reward_weight) || !std::isfinite(spec.healthy_reward)) {
    throw std::invalid_argument(file +
                                ": fields 'forward_reward_weight'/'healthy_reward' must be finite");
  }
  if (!std::isfinite(spec.reference.min) || !std::isfinite(spec.reference.max) ||
      !(spec.reference.min < spec.reference.max)) {
    throw std::invalid_argument(file + ": fields 'ref_min_score' < 'ref_max_score' must be finite");
  }
  return spec;
}

LocomotionEnv::LocomotionEnv(const std::string& scene) : LocomotionEnv(loadLocomotionSpec(scene)) {}

LocomotionEnv::LocomotionEnv(LocomotionSpec spec)
    : MujocoEnv(loadModelFromFile(spec.model_file), spec.frame_skip), spec_(std::move(spec)) {
  const mjModel* m = model();
  // The observation and reward read qpos[0] as x and qpos[1..2] as height and pitch: the model
  // must start with the planar root (rootx, rootz, rooty) and drive every actuator.
  if (m->njnt < 3 || m->jnt_type[0] != mjJNT_SLIDE || m->jnt_type[1] != mjJNT_SLIDE ||
      m->jnt_type[2] != mjJNT_HINGE || m->nq != m->nv || m->nu < 1) {
    throw std::invalid_argument(spec_.model_file +
                                ": expected a planar walker whose first joints are rootx "
                                "(slide), rootz (slide), rooty (hinge), with actuators");
  }
  reset(ResetRequest{});
}

Bounds LocomotionEnv::observationBounds() const {
  const double inf = std::numeric_limits<double>::infinity();
  Bounds bounds{Eigen::VectorXd::Constant(obsDim(), -inf),
                Eigen::VectorXd::Constant(obsDim(), inf)};
  bounds.low.tail(model()->nv).setConstant(-spec_.velocity_clip);
  bounds.high.tail(model()->nv).setConstant(spec_.velocity_clip);
  return bounds;
}

Bounds LocomotionEnv::actionBounds() const {
  const mjModel* m = model();
  Bounds bounds{Eigen::VectorXd(m->nu), Eigen::VectorXd(m->nu)};
  for (int i = 0; i < m->nu; ++i) {
    bounds.low[i] = m->actuator_ctrlrange[2 * i];
    bounds.high[i] = m->actuator_ctrlrange[2 * i + 1];
  }
  return bounds;
}

Eigen::VectorXd LocomotionEnv::observation() const {
  const mjModel* m = model();
  const mjData* d = data();
  Eigen::VectorXd obs(obsDim());
  for (int i = 1; i < m->nq; ++i) obs[i - 1] = d->qpos[i];
  const double clip = spec_.velocity_clip;
  for (int i = 0; i < m->nv; ++i) obs[m->nq - 1 + i] = std::clamp(d->qvel[i], -clip, clip);
  return obs;
}

Eigen::VectorXd LocomotionEnv::state() const {
  const mjModel* m = model();
  Eigen::VectorXd s(stateDim());
  for (int i = 0; i < m->nq; ++i) s[i] = data()->qpos[i];
  for (int i = 0; i < m->nv; ++i) s[m->nq + i] = data()->qvel[i];
  return s;
}

EnvInfo LocomotionEnv::info() const {
  return {{"x_position", data()->qpos[0]}, {"x_velocity", x_velocity_}};
}

void LocomotionEnv::resetScene(const ResetRequest& request) {
  if (request.goal && request.goal->size() > 0) {
    throw std::invalid_argument("goal: scene '" + spec_.name +
                                "' has no goal (it maximises return); leave goal empty");
  }
  const mjModel* m = model();
  Eigen::VectorXd start(stateDim());
  if (request.start) {
    requireFiniteVector(*request.start, stateDim(),
                        "start (full state: qpos " + std::to_string(m->nq) + " ++ qvel " +
                            std::to_string(m->nv) + ")");
    start = *request.start;
  } else {
    std::mt19937_64 rng(request.seed);
    std::uniform_real_distribution<double> noise(-spec_.reset_noise_scale, spec_.reset_noise_scale);
    for (int i = 0; i < m->nq; ++i) start[i] = m->qpos0[i] + noise(rng);
    for (int i = 0; i < m->nv; ++i) start[m->nq + i] = noise(rng);
  }
  mj_resetData(m, mutableData());
  x_velocity_ = 0.0;
  writeState(start);
}

double LocomotionEnv::advance(const Eigen::VectorXd& action) {
  const mjModel* m = model();
  mjData* d = mutableData();
  double ctrl_cost = 0.0;
  for (int i = 0; i < m->nu; ++i) {
    const double a =
        std::clamp(action[i], m->actuator_ctrlrange[2 * i], m->actuator_ctrlrange[2 * i + 1]);
    d->ctrl[i] = a;
    ctrl_cost += a * a;
  }
  const double x_before = d->qpos[0];
  simulate();
  x_velocity_ = (d->qpos[0] - x_before) / dt();
  return spec_.forward_reward_weight * x_velocity_ + spec_.healthy_reward -
         spec_.ctrl_cost_weight * ctrl_cost;
}

void LocomotionEnv::writeState(const Eigen::VectorXd& state) {
  const mjModel* m = model();
  requireFiniteVector(state, stateDim(),
                      "state (full state: qpos " + std::to_string(m->nq) + " ++ qvel " +
                          std::to_string(m->nv) + ")");
  mjData* d = mutableData();
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = state[i];
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = state[m->nq + i];
  for (int i = 0; i < m->nu; ++i) d->ctrl[i] = 0.0;
  mj_forward(m, d);
}

std::string LocomotionEnv::unhealthyReason() const {
  const mjModel* m = model();
  const mjData* d = data();
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(d->qpos[i])) return "qpos[" + std::to_string(i) + "] is not finite";
  }
  for (int i = 0; i < m->nv; ++i) {
    if (!std::isfinite(d->qvel[i])) return "qvel[" + std::to_string(i) + "] is not finite";
  }
  const double z = d->qpos[1];
  const double angle = d->qpos[2];
  if (!(z > spec_.healthy_z.first)) {
    return format("torso height %.4g <= %.4g", z, spec_.healthy_z.first);
  }
  if (!(z < spec_.healthy_z.second)) {
    return format("torso height %.4g >= %.4g", z, spec_.healthy_z.second);
  }
  if (!(angle > spec_.healthy_angle.first)) {
    return format("torso pitch %.4g <= %.4g", angle, spec_.healthy_angle.first);
  }
  if (!(angle < spec_.healthy_angle.second)) {
    return format("torso pitch %.4g >= %.4g", angle, spec_.healthy_angle.second);
  }
  if (spec_.healthy_state_max > 0.0) {
    // gym's state_vector()[2:]: qpos without x and z, then every qvel.
    for (int i = 2; i < m->nq + m->nv; ++i) {
      const double value = i < m->nq ? d->qpos[i] : d->qvel[i - m->nq];
      if (!(std::abs(value) < spec_.healthy_state_max)) {
        return "|state[" + std::to_string(i) + "]| = " + std::to_string(std::abs(value)) +
               " >= " + std::to_string(spec_.healthy_state_max);
      }
    }
  }
  return {};
}

}  // namespace hmd_sim
