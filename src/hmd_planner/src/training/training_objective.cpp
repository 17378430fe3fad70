#include "hmd_planner/training/training_objective.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "hmd_planner/planning/model_files.h"

namespace hmd_planner {
namespace {

// Initial weights come from the torch generator; seeding it here makes them depend on the
// objective's seed alone, not on whatever ran before in the process.
TemporalUNet seededUNet(const UNetConfig& config, uint64_t seed) {
  torch::manual_seed(seed);
  return TemporalUNet(config);
}

Mlp seededMlp(const MlpConfig& config, uint64_t seed) {
  torch::manual_seed(seed);
  return Mlp(config);
}

}  // namespace

ConditionMode parseConditionMode(const std::string& text) {
  if (text == "none") return ConditionMode::kNone;
  if (text == "start") return ConditionMode::kStart;
  if (text == "start_goal") return ConditionMode::kStartGoal;
  throw std::invalid_argument("condition: '" + text +
                              "' is not a mode, expected none, start or start_goal");
}

std::string toString(ConditionMode mode) {
  switch (mode) {
    case ConditionMode::kNone:
      return "none";
    case ConditionMode::kStart:
      return "start";
    case ConditionMode::kStartGoal:
      return "start_goal";
  }
  return "none";
}

Inpainting conditionFromWindow(const torch::Tensor& x0, int obs_first_column, ConditionMode mode) {
  Inpainting condition(x0.size(0), x0.size(1), x0.size(2));
  const int64_t obs = x0.size(2) - obs_first_column;
  if (mode != ConditionMode::kNone) {
    condition.set(0, obs_first_column, x0.select(1, 0).narrow(1, obs_first_column, obs));
  }
  if (mode == ConditionMode::kStartGoal) {
    condition.set(x0.size(1) - 1, obs_first_column,
                  x0.select(1, x0.size(1) - 1).narrow(1, obs_first_column, obs));
  }
  return condition;
}

Inpainting conditionAtIndices(const torch::Tensor& x0, int obs_first_column,
                              const std::vector<int>& indices) {
  Inpainting condition(x0.size(0), x0.size(1), x0.size(2));
  const int64_t obs = x0.size(2) - obs_first_column;
  for (int index : indices) {
    condition.set(index, obs_first_column, x0.select(1, index).narrow(1, obs_first_column, obs));
  }
  return condition;
}

void requireConditionIndices(const LevelWindow& level) {
  for (const auto& pattern : level.conditions) {
    if (pattern.empty()) throw std::invalid_argument("level conditions: empty index pattern");
    for (int index : pattern) {
      if (index < 0 || index >= level.window.horizon) {
        throw std::invalid_argument("level conditions: index " + std::to_string(index) +
                                    " lies outside a window of " +
                                    std::to_string(level.window.horizon) + " states");
      }
    }
  }
}

DiffusionObjective::DiffusionObjective(const TrajectoryDataset& dataset, const UNetConfig& unet,
                                       DiffusionConfig diffusion, std::vector<LevelWindow> levels,
                                       ConditionMode condition, uint64_t seed, bool mixed_levels)
    : unet_(unet),
      diffusion_(seededUNet(unet, seed), diffusion),
      levels_(std::move(levels)),
      condition_(condition),
      obs_first_column_(diffusion.action_dim),
      level_rng_(seed ^ 0x4C45564CULL),
      mixed_levels_(mixed_levels) {
  if (levels_.empty()) throw std::invalid_argument("diffusion objective: no level windows");
  for (size_t i = 0; i < levels_.size(); ++i) {
    const WindowSpec& w = levels_[i].window;
    const TrajectoryDataset& data = levels_[i].data ? *levels_[i].data : dataset;
    if (data.scene() != dataset.scene() || data.obsDim() != dataset.obsDim() ||
        data.actionDim() != dataset.actionDim()) {
      throw std::invalid_argument(
          "diffusion objective: level " + std::to_string(i) + "'s own data is " + data.scene() +
          " (obs_dim " + std::to_string(data.obsDim()) + ", action_dim " +
          std::to_string(data.actionDim()) + "), expected the recipe's " + dataset.scene() +
          " (obs_dim " + std::to_string(dataset.obsDim()) + ", action_dim " +
          std::to_string(dataset.actionDim()) + ")");
    }
    const int channels = w.channels(dataset.actionDim(), dataset.obsDim());
    if (channels != unet.transition_dim) {
      throw std::invalid_argument("diffusion objective: level " + std::to_string(i) +
                                  " windows have " + std::to_string(channels) +
                                  " channels, unet.transition_dim is " +
                                  std::to_string(unet.transition_dim));
    }
    if (w.include_actions != (diffusion.action_dim > 0) ||
        (w.include_actions && diffusion.action_dim != dataset.actionDim())) {
      throw std::invalid_argument(
          "diffusion objective: diffusion.action_dim must equal the dataset's action_dim when "
          "windows include actions, and 0 otherwise");
    }
    if ((levels_[i].level > 0) != (unet.num_levels > 0) || levels_[i].level > unet.num_levels) {
      throw std::invalid_argument(
          "diffusion objective: window level " + std::to_string(levels_[i].level) +
          " does not fit unet.num_levels " + std::to_string(unet.num_levels));
    }
    diffusion_.model()->requireLength(w.horizon);
    requireConditionIndices(levels_[i]);
    samplers_.emplace_back(data, w, seed + 7919 * (i + 1));
  }
}

std::vector<std::string> levelWindowReport(const DiffusionObjective& objective) {
  std::vector<std::string> lines;
  for (size_t i = 0; i < objective.levels().size(); ++i) {
    const LevelWindow& level = objective.levels()[i];
    const int64_t trajectories = objective.trajectories(i);
    const int64_t holding = objective.trajectoriesHoldingWindows(i);
    const std::string where =
        "level " + std::to_string(level.level) + " (" + std::to_string(level.window.horizon) +
        " states x stride " + std::to_string(level.window.stride) + ", " +
        std::to_string(level.window.span()) + " steps" +
        (level.window.pad_end > 0 ? ", its last " + std::to_string(level.window.pad_end) +
                                        " states may lie past a trajectory's end"
                                  : std::string()) +
        ")";
    lines.push_back(where + ": " + std::to_string(objective.validWindows(i)) +
                    " window starts in " + std::to_string(holding) + " of " +
                    std::to_string(trajectories) + " trajectories");
    if (holding < kFewWindowTrajectories) {
      lines.push_back("warning: " + where + " draws every window from " + std::to_string(holding) +
                      " trajectories: it will learn those few paths; " +
                      "longer trajectories (more PTE rounds) or a shorter window widen it");
    }
  }
  return lines;
}

std::shared_ptr<torch::nn::Module> DiffusionObjective::makeTwin() const {
  return TemporalUNet(unet_).ptr();
}

torch::Tensor DiffusionObjective::loss(int64_t batch, at::Generator& generator) {
  if (!mixed_levels_) {
    std::uniform_int_distribution<size_t> pick(0, levels_.size() - 1);
    return levelLoss(pick(level_rng_), batch, generator);
  }
  // The loss is a mean over samples, so the share-weighted sum of per-level sub-batch losses is
  // the loss of one batch that mixes the levels.
  const auto count = static_cast<int64_t>(levels_.size());
  torch::Tensor total;
  for (int64_t i = 0; i < count; ++i) {
    const int64_t share = batch / count + (i < batch % count ? 1 : 0);
    if (share == 0) continue;
    const torch::Tensor part = levelLoss(static_cast<size_t>(i), share, generator) *
                               (static_cast<double>(share) / static_cast<double>(batch));
    total = total.defined() ? total + part : part;
  }
  return total;
}

torch::Tensor DiffusionObjective::levelLoss(size_t i, int64_t batch, at::Generator& generator) {
  const torch::Tensor x0 = samplers_[i].sample(batch);
  torch::Tensor level;
  if (levels_[i].level > 0) level = torch::full({batch}, levels_[i].level, torch::kLong);
  const auto& patterns = levels_[i].conditions;
  if (patterns.empty()) {
    return diffusion_.loss(x0, conditionFromWindow(x0, obs_first_column_, condition_), level,
                           generator);
  }
  std::uniform_int_distribution<size_t> pick_pattern(0, patterns.size() - 1);
  return diffusion_.loss(
      x0, conditionAtIndices(x0, obs_first_column_, patterns[pick_pattern(level_rng_)]), level,
      generator);
}

void DiffusionObjective::describe(YAML::Emitter& out) const {
  out << YAML::BeginMap;
  out << YAML::Key << "unet" << YAML::Value;
  emitConfig(out, unet_);
  out << YAML::Key << "diffusion" << YAML::Value;
  emitConfig(out, diffusion_.config());
  out << YAML::Key << "condition" << YAML::Value << toString(condition_);
  out << YAML::Key << "level_batches" << YAML::Value << (mixed_levels_ ? "mixed" : "single");
  out << YAML::Key << "levels" << YAML::Value << YAML::BeginSeq;
  for (const auto& level : levels_) {
    out << YAML::BeginMap << YAML::Key << "level" << YAML::Value << level.level << YAML::Key
        << "window" << YAML::Value;
    emitConfig(out, level.window);
    out << YAML::Key << "conditions" << YAML::Value << YAML::BeginSeq;
    for (const auto& pattern : level.conditions) out << YAML::Flow << pattern;
    out << YAML::EndSeq;
    if (!level.data_bags.empty()) {
      out << YAML::Key << "datasets" << YAML::Value << YAML::Flow << level.data_bags;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
}

std::string DiffusionObjective::samplerState() const {
  std::ostringstream out;
  out << level_rng_ << "\n";
  for (const auto& sampler : samplers_) out << sampler.rngState() << "\n";
  return out.str();
}

void DiffusionObjective::setSamplerState(const std::string& state) {
  std::istringstream in(state);
  std::string line;
  if (!std::getline(in, line)) throw std::invalid_argument("diffusion objective: empty state");
  std::istringstream(line) >> level_rng_;
  for (auto& sampler : samplers_) {
    if (!std::getline(in, line)) throw std::invalid_argument("diffusion objective: short state");
    sampler.setRngState(line);
  }
}

namespace {

MlpConfig headConfig(HeadObjective::Head head, int obs_dim, int action_dim,
                     std::vector<int> hidden) {
  MlpConfig config = head == HeadObjective::Head::kInverseDynamics
                         ? inverseDynamicsConfig(obs_dim, action_dim)
                         : rewardConfig(obs_dim, action_dim);
  config.hidden = std::move(hidden);
  return config;
}

}  // namespace

HeadObjective::HeadObjective(const TrajectoryDataset& dataset, Head head, std::vector<int> hidden,
                             uint64_t seed)
    : head_(head),
      obs_dim_(dataset.obsDim()),
      action_dim_(dataset.actionDim()),
      mlp_(seededMlp(headConfig(head, dataset.obsDim(), dataset.actionDim(), std::move(hidden)),
                     seed)),
      sampler_(dataset, WindowSpec{2, 1, true}, seed) {}

std::string HeadObjective::kind() const {
  return head_ == Head::kInverseDynamics ? "inverse_dynamics" : "reward";
}

std::shared_ptr<torch::nn::Module> HeadObjective::makeTwin() const {
  return Mlp(mlp_->config()).ptr();
}

torch::Tensor HeadObjective::loss(int64_t batch, at::Generator& /*generator*/) {
  using torch::indexing::Slice;
  const torch::Tensor rows = sampler_.sampleRows(batch);  // [B, 2, Da + Do + 1]
  const torch::Tensor actions = rows.index({Slice(), 0, Slice(0, action_dim_)});
  const torch::Tensor s0 = rows.index({Slice(), 0, Slice(action_dim_, action_dim_ + obs_dim_)});
  if (head_ == Head::kInverseDynamics) {
    const torch::Tensor s1 = rows.index({Slice(), 1, Slice(action_dim_, action_dim_ + obs_dim_)});
    return torch::mse_loss(mlp_->forward(torch::cat({s0, s1}, 1)), actions);
  }
  const torch::Tensor reward = rows.index({Slice(), 0, Slice(action_dim_ + obs_dim_)});
  return torch::mse_loss(mlp_->forward(torch::cat({s0, actions}, 1)), reward);
}

void HeadObjective::describe(YAML::Emitter& out) const {
  out << YAML::BeginMap << YAML::Key << "mlp" << YAML::Value;
  emitConfig(out, mlp_->config());
  out << YAML::EndMap;
}

}  // namespace hmd_planner

namespace hmd_planner {
namespace {

MlpConfig depthConfig(int levels, std::vector<int> hidden) {
  // APP's predictor reads the start and goal positions (x, y each).
  MlpConfig config = depthPredictorConfig(2, levels);
  config.hidden = std::move(hidden);
  return config;
}

}  // namespace

DepthObjective::DepthObjective(const TrajectoryDataset& dataset, std::vector<int> level_spans,
                               std::vector<int> hidden, uint64_t seed)
    : dataset_(dataset),
      spans_(std::move(level_spans)),
      mlp_(seededMlp(depthConfig(static_cast<int>(spans_.size()), std::move(hidden)), seed)),
      rng_(seed) {
  if (spans_.empty() || !std::is_sorted(spans_.begin(), spans_.end()) || spans_.front() < 1) {
    throw std::invalid_argument("depth objective: level_spans must be positive and increasing");
  }
  if (dataset.obsDim() < 2) throw std::invalid_argument("depth objective: needs (x, y) states");
}

std::shared_ptr<torch::nn::Module> DepthObjective::makeTwin() const {
  return Mlp(mlp_->config()).ptr();
}

int DepthObjective::levelFor(int distance) const {
  for (size_t i = 0; i < spans_.size(); ++i) {
    if (spans_[i] >= distance) return static_cast<int>(i) + 1;
  }
  return static_cast<int>(spans_.size());
}

torch::Tensor DepthObjective::loss(int64_t batch, at::Generator& /*generator*/) {
  torch::Tensor inputs = torch::empty({batch, 4});
  torch::Tensor labels = torch::empty({batch}, torch::kLong);
  float* in = inputs.data_ptr<float>();
  int64_t* label = labels.data_ptr<int64_t>();
  std::uniform_int_distribution<int64_t> pick(0, dataset_.trajectories() - 1);
  const int position = dataset_.actionDim();  // x, y are the first observation columns
  for (int64_t b = 0; b < batch; ++b) {
    int64_t trajectory = pick(rng_);
    while (dataset_.length(trajectory) < 2) trajectory = pick(rng_);
    const int length = dataset_.length(trajectory);
    std::uniform_int_distribution<int> distance(1, std::min(length - 1, spans_.back()));
    const int d = distance(rng_);
    std::uniform_int_distribution<int> start(0, length - 1 - d);
    const int t = start(rng_);
    const float* s0 = dataset_.row(trajectory, t) + position;
    const float* sg = dataset_.row(trajectory, t + d) + position;
    in[4 * b + 0] = s0[0];
    in[4 * b + 1] = s0[1];
    in[4 * b + 2] = sg[0];
    in[4 * b + 3] = sg[1];
    label[b] = levelFor(d) - 1;
  }
  return torch::cross_entropy_loss(mlp_->forward(inputs), labels);
}

void DepthObjective::describe(YAML::Emitter& out) const {
  out << YAML::BeginMap << YAML::Key << "mlp" << YAML::Value;
  emitConfig(out, mlp_->config());
  out << YAML::Key << "level_spans" << YAML::Value << YAML::Flow << spans_ << YAML::EndMap;
}

std::string DepthObjective::samplerState() const {
  std::ostringstream out;
  out << rng_;
  return out.str();
}

void DepthObjective::setSamplerState(const std::string& state) {
  std::istringstream in(state);
  in >> rng_;
  if (!in) throw std::invalid_argument("depth objective: malformed sampler state");
}

}  // namespace hmd_planner
