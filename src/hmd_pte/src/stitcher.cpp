#include "hmd_pte/stitcher.h"

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "hmd_planner/planning/model_files.h"
#include "hmd_sim/env.h"

namespace hmd_pte {
namespace {

using hmd_planner::ModelError;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

StitchModels loadStitchModels(const std::string& dir) {
  StitchModels models;
  models.stitcher = hmd_planner::loadDiffusionModel(dir + "/stitcher");
  models.inverse_dynamics =
      hmd_planner::loadHeadModel(dir + "/inverse_dynamics", "inverse_dynamics");
  const std::string where = dir + "/stitcher/config.yaml";
  const auto& levels = models.stitcher.levels;
  if (levels.size() != 1 || levels[0].level != 0) {
    throw ModelError(where +
                     ": field 'levels' must hold exactly one level 0 window (a flat "
                     "Diffuser), found " +
                     std::to_string(levels.size()));
  }
  const auto& window = levels[0].window;
  if (window.stride != 1 || window.include_actions) {
    throw ModelError(where +
                     ": field 'levels[0].window' must have stride 1 and "
                     "include_actions false: bridges are dense observation sequences");
  }
  models.horizon = window.horizon;
  const auto& s = models.stitcher.header;
  const auto& id = models.inverse_dynamics.header;
  const std::string id_where = dir + "/inverse_dynamics/config.yaml";
  auto requireSameData = [&](const hmd_planner::ModelHeader& head, const std::string& head_where) {
    if (head.scene != s.scene) {
      throw ModelError(head_where + ": field 'scene' is '" + head.scene + "', the stitcher's is '" +
                       s.scene + "'");
    }
    if (head.obs_dim != s.obs_dim || head.action_dim != s.action_dim) {
      throw ModelError(head_where + ": fields 'obs_dim'/'action_dim' (" +
                       std::to_string(head.obs_dim) + ", " + std::to_string(head.action_dim) +
                       ") do not match the stitcher's (" + std::to_string(s.obs_dim) + ", " +
                       std::to_string(s.action_dim) + ")");
    }
  };
  requireSameData(id, id_where);
  if (std::filesystem::exists(dir + "/reward")) {
    models.reward = hmd_planner::loadHeadModel(dir + "/reward", "reward");
    requireSameData(models.reward->header, dir + "/reward/config.yaml");
  }
  return models;
}

StitchCounts& StitchCounts::operator+=(const StitchCounts& other) {
  attempted += other.attempted;
  accepted += other.accepted;
  no_target += other.no_target;
  wall += other.wall;
  step += other.step;
  gap_sum += other.gap_sum;
  denoise_seconds += other.denoise_seconds;
  seconds += other.seconds;
  return *this;
}

Stitcher::Stitcher(StitchModels models, std::shared_ptr<const hmd_sim::SceneAdapter> scene,
                   const StitchConfig& config, double max_step, std::vector<double> reach_scale)
    : models_(std::move(models)),
      scene_(std::move(scene)),
      reach_dims_(scene_->reachDims()),
      velocity_of_position_(scene_->velocityOfPosition()),
      config_(config),
      check_(scene_, max_step, std::move(reach_scale)),
      obs_dim_(models_.stitcher.header.obs_dim),
      action_dim_(models_.stitcher.header.action_dim),
      dt_(scene_->controlPeriod()) {
  if (!(dt_ > 0.0)) throw std::invalid_argument("stitcher: the control period must be > 0");
  if (models_.stitcher.header.scene != scene_->scene()) {
    throw std::invalid_argument("stitcher: the models are for scene '" +
                                models_.stitcher.header.scene + "', the run is for '" +
                                scene_->scene() + "'");
  }
  for (const auto& [position, velocity] : velocity_of_position_) {
    if (std::max(position, velocity) >= obs_dim_) {
      throw std::invalid_argument("stitcher: scene '" + scene_->scene() +
                                  "' pairs observation columns beyond the models' obs_dim " +
                                  std::to_string(obs_dim_));
    }
  }
  if (config_.source_context + config_.max_prefix + 2 > models_.horizon) {
    throw std::invalid_argument(
        "stitcher: source_context " + std::to_string(config_.source_context) + " and max_prefix " +
        std::to_string(config_.max_prefix) + " leave no free state in a " +
        std::to_string(models_.horizon) +
        "-state window: expected source_context + max_prefix <= horizon - 2");
  }
  if (config_.min_bridge_index >= models_.horizon) {
    throw std::invalid_argument(
        "stitcher: min_bridge_index " + std::to_string(config_.min_bridge_index) +
        " must be below the bridge horizon " + std::to_string(models_.horizon));
  }
  sampler_.sampler = config_.sampler;
  sampler_.steps = config_.steps;
  if (config_.clip_to_observation_bounds || config_.clip_to_state_box) {
    // The models are the scene's (checked above), so the bounds have obs_dim_ columns;
    // clampToBounds checks them again per call. Infinite bounds stay infinite in float: those
    // columns are left as sampled.
    const double inf = std::numeric_limits<double>::infinity();
    Eigen::VectorXd low = Eigen::VectorXd::Constant(obs_dim_, -inf);
    Eigen::VectorXd high = Eigen::VectorXd::Constant(obs_dim_, inf);
    const auto intersect = [&](const hmd_sim::Bounds& bounds) {
      low = low.cwiseMax(bounds.low);
      high = high.cwiseMin(bounds.high);
    };
    if (config_.clip_to_observation_bounds) intersect(scene_->makeEnv()->observationBounds());
    if (config_.clip_to_state_box) intersect(scene_->stateBox());
    const Eigen::VectorXf low_f = low.cast<float>();
    const Eigen::VectorXf high_f = high.cast<float>();
    clamp_low_.assign(low_f.data(), low_f.data() + low_f.size());
    clamp_high_.assign(high_f.data(), high_f.data() + high_f.size());
  }
}

torch::Tensor Stitcher::normalizeObs(const float* obs, int rows) const {
  const torch::Tensor raw =
      torch::from_blob(const_cast<float*>(obs), {rows, obs_dim_}, torch::kFloat32).clone();
  return models_.stitcher.header.normalizer.normalizeColumns(raw, action_dim_);
}

void Stitcher::smoothPath(std::vector<float>& path) const {
  const int rows = static_cast<int>(path.size()) / obs_dim_;
  std::vector<float> next = path;
  for (int pass = 0; pass < config_.smooth_iterations; ++pass) {
    for (int q = 1; q + 1 < rows; ++q) {
      for (const int d : reach_dims_) {
        next[q * obs_dim_ + d] =
            0.25F * (path[(q - 1) * obs_dim_ + d] + 2.0F * path[q * obs_dim_ + d] +
                     path[(q + 1) * obs_dim_ + d]);
      }
    }
    path.swap(next);
    next = path;
  }
  for (int q = 1; q + 1 < rows; ++q) {
    for (const auto& [d, v] : velocity_of_position_) {
      path[q * obs_dim_ + v] =
          static_cast<float>((path[q * obs_dim_ + d] - path[(q - 1) * obs_dim_ + d]) / dt_);
    }
  }
}

std::vector<float> Stitcher::bridgeRewards(const std::vector<std::vector<float>>& paths,
                                           const float* actions) const {
  int64_t count = 0;
  for (const auto& path : paths) count += static_cast<int64_t>(path.size()) / obs_dim_ - 1;
  Eigen::MatrixXd states(count, obs_dim_);
  Eigen::MatrixXd taken(count, action_dim_);
  int64_t i = 0;
  for (const auto& path : paths) {
    const int rows = static_cast<int>(path.size()) / obs_dim_;
    for (int q = 0; q + 1 < rows; ++q, ++i) {
      for (int d = 0; d < obs_dim_; ++d) states(i, d) = path[q * obs_dim_ + d];
      for (int a = 0; a < action_dim_; ++a) taken(i, a) = actions[i * action_dim_ + a];
    }
  }
  const Eigen::VectorXd rewards = hmd_planner::inferRewards(*models_.reward, states, taken);
  return {rewards.data(), rewards.data() + rewards.size()};
}

torch::Tensor Stitcher::sampleBridges(const hmd_planner::Inpainting& condition,
                                      at::Generator& generator, StitchCounts& counts) {
  const auto start = Clock::now();
  torch::NoGradGuard no_grad;
  const torch::Tensor x =
      hmd_planner::sampleWith(*models_.stitcher.diffusion, condition, {}, sampler_, generator);
  torch::Tensor bridges =
      models_.stitcher.header.normalizer.unnormalizeColumns(x, action_dim_).contiguous();
  counts.denoise_seconds += secondsSince(start);
  return bridges;
}

int Stitcher::chooseHit(const std::vector<TargetHit>& hits, int64_t targets,
                        std::mt19937_64& rng) const {
  if (hits.empty()) return -1;
  if (config_.candidates > 0) {
    std::binomial_distribution<int64_t> reachable_draws(
        config_.candidates, static_cast<double>(hits.size()) / static_cast<double>(targets));
    if (reachable_draws(rng) == 0) return -1;
  }
  return static_cast<int>(std::uniform_int_distribution<size_t>(0, hits.size() - 1)(rng));
}

std::vector<StitchedTrajectory> Stitcher::stitchBatch(
    const std::vector<const hmd_sim::TrajectoryRecord*>& sources,
    const std::vector<hmd_sim::TrajectoryRecord>& targets, const TargetIndex& index,
    std::mt19937_64& rng, at::Generator& generator, StitchCounts& counts) {
  const auto start = Clock::now();
  const int horizon = models_.horizon;
  const auto batch = static_cast<int64_t>(sources.size());
  std::vector<StitchedTrajectory> stitched;
  if (batch == 0) return stitched;
  for (const auto* source : sources) {
    if (source->obs_dim != obs_dim_ || source->action_dim != action_dim_) {
      throw std::invalid_argument(
          "stitcher: source " + std::to_string(source->id) + " has dims (" +
          std::to_string(source->obs_dim) + ", " + std::to_string(source->action_dim) +
          "), the models (" + std::to_string(obs_dim_) + ", " + std::to_string(action_dim_) + ")");
    }
  }
  counts.attempted += batch;

  // The source's last `context` states lead the window (fewer when the source is shorter).
  auto pinSource = [&](hmd_planner::Inpainting& condition, int64_t row,
                       const hmd_sim::TrajectoryRecord& s) {
    const int context = std::min(config_.source_context, s.length());
    const torch::Tensor tail = normalizeObs(s.observationAt(s.length() - context), context);
    for (int q = 0; q < context; ++q) condition.setSample(row, q, 0, tail[q]);
    return context;
  };
  hmd_planner::Inpainting from_source(batch, horizon, obs_dim_);
  std::vector<int> context(static_cast<size_t>(batch));
  for (int64_t b = 0; b < batch; ++b) {
    context[static_cast<size_t>(b)] = pinSource(from_source, b, *sources[static_cast<size_t>(b)]);
  }
  const torch::Tensor bridges = sampleBridges(from_source, generator, counts);

  struct Choice {
    int64_t source;
    TargetHit hit;
  };
  std::vector<Choice> chosen;
  for (int64_t b = 0; b < batch; ++b) {
    const float* bridge = bridges[b].data_ptr<float>();
    const int min_index = std::max(config_.min_bridge_index, context[static_cast<size_t>(b)]);
    const auto hits = index.reachable(bridge, horizon, obs_dim_, min_index);
    const int pick = chooseHit(hits, index.targets(), rng);
    if (pick < 0) {
      ++counts.no_target;
      continue;
    }
    chosen.push_back({b, hits[static_cast<size_t>(pick)]});
  }
  if (chosen.empty()) {
    counts.seconds += secondsSince(start);
    return stitched;
  }

  const auto n = static_cast<int64_t>(chosen.size());
  hmd_planner::Inpainting joined(n, horizon, obs_dim_);
  for (int64_t i = 0; i < n; ++i) {
    const auto& c = chosen[static_cast<size_t>(i)];
    const auto* s = sources[static_cast<size_t>(c.source)];
    const auto& t = targets[static_cast<size_t>(c.hit.target)];
    pinSource(joined, i, *s);
    const torch::Tensor head = normalizeObs(t.observationAt(0), c.hit.k + 1);
    for (int q = 0; q <= c.hit.k; ++q) joined.setSample(i, horizon - 1 - c.hit.k + q, 0, head[q]);
  }
  const torch::Tensor refined = sampleBridges(joined, generator, counts);

  // Emitted per stitch: source, the refined bridge's free interior [context, horizon - 1 - k),
  // target.
  std::vector<std::vector<float>> paths;
  std::vector<Choice> kept;
  for (int64_t i = 0; i < n; ++i) {
    const auto& c = chosen[static_cast<size_t>(i)];
    const auto* s = sources[static_cast<size_t>(c.source)];
    const auto& t = targets[static_cast<size_t>(c.hit.target)];
    const int first = context[static_cast<size_t>(c.source)];
    const int interior = horizon - 1 - c.hit.k - first;
    std::vector<float> path;
    path.reserve(static_cast<size_t>(interior + 2) * static_cast<size_t>(obs_dim_));
    const float* last = s->observationAt(s->length() - 1);
    path.insert(path.end(), last, last + obs_dim_);
    const float* r = refined[i].data_ptr<float>();
    path.insert(path.end(), r + std::ptrdiff_t{first} * obs_dim_,
                r + std::ptrdiff_t{first + interior} * obs_dim_);
    path.insert(path.end(), t.observationAt(0), t.observationAt(0) + obs_dim_);
    holdAgreeingColumns(path.data(), obs_dim_, interior + 2);
    if (config_.smooth_iterations > 0) smoothPath(path);
    if (!clamp_low_.empty()) {
      clampToBounds(path.data(), obs_dim_, 1, interior + 1, clamp_low_, clamp_high_);
    }
    const BridgeVerdict verdict =
        config_.check_end_states
            ? check_.check(path.data(), obs_dim_, 0, interior + 2)
            : check_.checkBetweenDataStates(path.data(), obs_dim_, 0, interior + 2);
    if (verdict == BridgeVerdict::kWall) {
      ++counts.wall;
    } else if (verdict == BridgeVerdict::kStep) {
      ++counts.step;
    } else {
      paths.push_back(std::move(path));
      kept.push_back(c);
    }
  }
  if (kept.empty()) {
    counts.seconds += secondsSince(start);
    return stitched;
  }

  // One inverse-dynamics call labels every transition out of the source's last state and
  // through each bridge, up to the target's first state.
  std::vector<float> pairs;
  for (const auto& path : paths) {
    const int rows = static_cast<int>(path.size()) / obs_dim_;
    for (int q = 0; q + 1 < rows; ++q) {
      pairs.insert(pairs.end(), path.begin() + std::ptrdiff_t{q} * obs_dim_,
                   path.begin() + std::ptrdiff_t{q + 2} * obs_dim_);
    }
  }
  auto& id = models_.inverse_dynamics;
  torch::Tensor actions;
  {
    torch::NoGradGuard no_grad;
    const auto count = static_cast<int64_t>(pairs.size()) / (int64_t{2} * obs_dim_);
    const torch::Tensor states =
        id.header.normalizer
            .normalizeColumns(
                torch::from_blob(pairs.data(), {count * 2, obs_dim_}, torch::kFloat32), action_dim_)
            .view({count, int64_t{2} * obs_dim_});
    actions = id.header.normalizer.unnormalizeColumns(id.mlp->forward(states), 0).contiguous();
  }

  const float* action = actions.data_ptr<float>();
  // Scenes whose reward needs more than the states (locomotion's x velocity) keep the recorded
  // rewards of source and target and label only the bridge's transitions with the reward head.
  const bool learned_rewards = models_.reward.has_value();
  const std::vector<float> bridge_rewards =
      learned_rewards ? bridgeRewards(paths, action) : std::vector<float>{};
  const float* bridge_reward = bridge_rewards.data();
  for (size_t i = 0; i < kept.size(); ++i) {
    const auto* s = sources[static_cast<size_t>(kept[i].source)];
    const auto& t = targets[static_cast<size_t>(kept[i].hit.target)];
    const auto& path = paths[i];
    const int bridge_actions = static_cast<int>(path.size()) / obs_dim_ - 1;
    hmd_sim::TrajectoryRecord out;
    out.scene = s->scene;
    out.obs_dim = obs_dim_;
    out.action_dim = action_dim_;
    out.source = hmd_sim::TrajectorySource::kPte;
    out.parent_ids = {s->id, t.id};
    out.observations = s->observations;
    out.observations.insert(out.observations.end(), path.begin() + obs_dim_, path.end() - obs_dim_);
    out.observations.insert(out.observations.end(), t.observations.begin(), t.observations.end());
    out.actions.assign(s->actions.begin(), s->actions.end() - action_dim_);
    const std::ptrdiff_t bridge_values = std::ptrdiff_t{bridge_actions} * action_dim_;
    out.actions.insert(out.actions.end(), action, action + bridge_values);
    action += bridge_values;
    out.actions.insert(out.actions.end(), t.actions.begin(), t.actions.end());
    out.goal = t.goal;
    out.terminated = t.terminated;
    out.truncated = t.truncated;
    if (!scene_->labelRewardsFromStates(out)) {
      if (!learned_rewards) {
        throw std::invalid_argument("stitcher: scene '" + scene_->scene() +
                                    "' needs a learned reward head to label stitched rewards: "
                                    "train one (kind: reward) into the models' reward/ directory");
      }
      out.rewards.assign(s->rewards.begin(), s->rewards.end() - 1);
      out.rewards.insert(out.rewards.end(), bridge_reward, bridge_reward + bridge_actions);
      out.rewards.insert(out.rewards.end(), t.rewards.begin(), t.rewards.end());
    }
    if (learned_rewards) bridge_reward += bridge_actions;
    stitched.push_back({std::move(out), kept[i].hit.distance});
  }
  counts.accepted += static_cast<int64_t>(kept.size());
  counts.seconds += secondsSince(start);
  return stitched;
}

}  // namespace hmd_pte
