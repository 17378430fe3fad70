#include "hmd_planner/planning/recursive_planner.h"

#include <c10/core/InferenceMode.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace hmd_planner {
namespace {

using torch::indexing::Slice;

// Normalised [D] observation of the obs columns (they follow the actions in the normaliser).
torch::Tensor normalizeObs(const DiffusionModel& model, const Eigen::VectorXd& obs) {
  return model.header.normalizer.normalizeColumns(toTensor(obs), model.header.action_dim);
}

torch::Tensor unnormalizeObs(const DiffusionModel& model, const torch::Tensor& obs) {
  return model.header.normalizer.unnormalizeColumns(obs, model.header.action_dim);
}

// The action channels the model plans before the observation in every window: the dataset's
// action_dim when its windows include actions (every level's alike, as training requires), else 0.
int64_t plannedActionDim(const DiffusionModel& model) {
  return model.levels.front().window.include_actions ? model.header.action_dim : 0;
}

// The observation columns of normalised windows [..., da + obs_dim], unnormalised.
torch::Tensor unnormalizeStates(const DiffusionModel& model, const torch::Tensor& x) {
  const int64_t da = plannedActionDim(model);
  return unnormalizeObs(model, x.slice(-1, da, da + model.header.obs_dim));
}

// Actions between consecutive dense states from the inverse-dynamics head (empty without one).
Eigen::MatrixXd inferDenseActions(const std::optional<HeadModel>& head,
                                  const Eigen::MatrixXd& dense) {
  if (!head || dense.rows() < 2) return {};
  return inferActions(*head, dense.topRows(dense.rows() - 1), dense.bottomRows(dense.rows() - 1));
}

// Throws std::invalid_argument unless `value` scores the windows `model` plans (`window`, with
// `channels` per step) on the model's schedule and scene; `planner` names the planning side.
void requireValueFits(const ValueModel& value, const DiffusionModel& model,
                      const WindowSpec& window, int channels, const std::string& planner) {
  const ValueConfig& v = value.value->config();
  auto kind = [](bool actions) { return actions ? "with actions" : "states only"; };
  if (v.horizon != window.horizon || v.transition_dim != channels || v.stride != window.stride ||
      v.include_actions != window.include_actions) {
    throw std::invalid_argument(
        "value: the head scores windows of " + std::to_string(v.horizon) + " x " +
        std::to_string(v.transition_dim) + " (stride " + std::to_string(v.stride) + ", " +
        kind(v.include_actions) + "), " + planner + " plans " + std::to_string(window.horizon) +
        " x " + std::to_string(channels) + " (stride " + std::to_string(window.stride) + ", " +
        kind(window.include_actions) + ")");
  }
  if (value.n_steps != model.diffusion->config().n_steps) {
    throw std::invalid_argument("value: the head was trained on " + std::to_string(value.n_steps) +
                                " diffusion steps, " + planner + " on " +
                                std::to_string(model.diffusion->config().n_steps));
  }
  if (value.header.scene != model.header.scene) {
    throw std::invalid_argument("value: trained on '" + value.header.scene + "', " + planner +
                                " on '" + model.header.scene + "'");
  }
}

// Scores the final samples x [C, H, D] (normalised) with the value at t = 0 into
// result.candidate_value and returns the most valuable candidate. The value head runs outside
// the planners' inference mode, as guidance does.
int keepMostValuable(const ValueModel& value, const torch::Tensor& x, PlanResult& result) {
  torch::Tensor values;
  {
    c10::InferenceMode outside_inference(false);
    torch::NoGradGuard no_grad;
    values = value(x.clone(), torch::zeros({x.size(0)}, torch::kLong));
  }
  int best = 0;
  for (int64_t c = 0; c < x.size(0); ++c) {
    result.candidate_value.push_back(values[c].item<double>());
    if (result.candidate_value.back() > result.candidate_value[static_cast<size_t>(best)]) {
      best = static_cast<int>(c);
    }
  }
  return best;
}

// The kept plan's share of feasible steps: pickCandidate kept the most feasible candidate (the
// result's own feasibility is filled only after sampling).
double keptFeasibility(const PlanResult& plan) {
  const std::vector<double>& scored = plan.candidate_feasibility;
  return *std::max_element(scored.begin(), scored.end());
}

}  // namespace

void LevelLayout::validate() const {
  if (strides.empty() || strides.front() != 1) {
    throw std::invalid_argument("levels: strides must start at 1 (the dense level)");
  }
  for (size_t i = 1; i < strides.size(); ++i) {
    if (strides[i] <= strides[i - 1] || strides[i] % strides[i - 1] != 0) {
      throw std::invalid_argument(
          "levels: each stride must be an integer multiple of the one "
          "below it");
    }
    if ((window - 1) / (strides[i] / strides[i - 1]) < 1) {
      throw std::invalid_argument("levels: a window must hold at least one parent segment");
    }
  }
  if (top_intervals < 1 || top_intervals >= window) {
    throw std::invalid_argument("levels: top_intervals must be in [1, window)");
  }
  for (size_t i = 0; i < goal_intervals.size(); ++i) {
    if (goal_intervals[i] < 1 || goal_intervals[i] > top_intervals ||
        (i > 0 && goal_intervals[i] <= goal_intervals[i - 1])) {
      throw std::invalid_argument("levels: goal_intervals must ascend within [1, top_intervals = " +
                                  std::to_string(top_intervals) + "]");
    }
  }
  if (!(goal_interval_slack >= 0.0 && goal_interval_slack <= 1.0)) {
    throw std::invalid_argument("levels: goal_interval_slack must be in [0, 1]");
  }
}

int LevelLayout::levelFor(int budget_steps) const {
  for (int level = 1; level <= levels(); ++level) {
    if (span(level) >= budget_steps) return level;
  }
  return levels();
}

int LevelLayout::intervalsFor(int level, int budget_steps) const {
  const int stride = strides[static_cast<size_t>(level - 1)];
  // Rounded up without forming budget + stride, which overflows for budgets near INT_MAX.
  const int intervals = budget_steps / stride + (budget_steps % stride != 0 ? 1 : 0);
  return std::clamp(intervals, 1, top_intervals);
}

RecursivePlanner::RecursivePlanner(std::shared_ptr<const hmd_sim::SceneAdapter> scene,
                                   DiffusionModel diffusion, std::optional<HeadModel> depth,
                                   std::optional<HeadModel> inverse_dynamics, LevelLayout layout,
                                   SamplerSettings defaults, int candidates,
                                   std::optional<ValueModel> value, GuideSettings guide)
    : Planner(std::move(scene), diffusion.header.obs_dim, diffusion.header.action_dim,
              std::move(defaults), candidates),
      model_(std::move(diffusion)),
      depth_(std::move(depth)),
      inverse_dynamics_(std::move(inverse_dynamics)),
      layout_(std::move(layout)),
      value_(std::move(value)),
      guide_(guide) {
  layout_.validate();
  const UNetConfig& unet = model_.diffusion->model()->config();
  if (unet.num_levels != layout_.levels()) {
    throw std::invalid_argument("hmd: the diffusion model conditions on " +
                                std::to_string(unet.num_levels) + " levels, the planner has " +
                                std::to_string(layout_.levels()));
  }
  model_.diffusion->model()->requireLength(layout_.window);
  if (depth_ && depth_->mlp->config().output_dim != layout_.levels()) {
    throw std::invalid_argument("hmd: the depth predictor scores " +
                                std::to_string(depth_->mlp->config().output_dim) +
                                " levels, the planner has " + std::to_string(layout_.levels()));
  }
  guide_.validate();
  if (value_) {
    // Every level plans actions or none does: loadDiffusionModel holds each level's channels to
    // the U-Net's.
    const int da = static_cast<int>(plannedActionDim(model_));
    requireValueFits(*value_, model_, WindowSpec{layout_.window, layout_.strides.back(), da > 0},
                     da + obs_dim_, "the top level");
  }
}

int RecursivePlanner::ponder(const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  if (!depth_) return layout_.levels();
  torch::NoGradGuard no_grad;
  const int da = depth_->header.action_dim;
  const Normalizer& n = depth_->header.normalizer;
  const torch::Tensor s = n.normalizeColumns(toTensor(start), da);
  const torch::Tensor g = n.normalizeColumns(toTensor(goal), da);
  const torch::Tensor logits = depth_->mlp->forward(torch::cat({s, g}).unsqueeze(0));
  return static_cast<int>(logits.argmax(1).item<int64_t>()) + 1;
}

torch::Tensor RecursivePlanner::refine(const torch::Tensor& parent, int level,
                                       const ValidatedRequest& request, at::Generator& generator) {
  const bool first_only = request.request.first_segment_only;
  const int64_t candidates = parent.size(0);
  const int64_t segments = parent.size(1) - 1;
  const int m = layout_.ratio(level);
  const int g = layout_.segmentsPerWindow(level);
  const int64_t windows = first_only ? 1 : (segments + g - 1) / g;
  const int64_t dim = parent.size(2);
  // Only the parent's states pin the windows: a model that plans actions chooses them at each
  // level for its own steps (a jumpy level's action at a subgoal says little about the dense
  // step that follows it).
  const int64_t da = plannedActionDim(model_);
  Inpainting condition(candidates * windows, layout_.window, dim);
  for (int64_t c = 0; c < candidates; ++c) {
    for (int64_t w = 0; w < windows; ++w) {
      const int64_t row = c * windows + w;
      const int64_t first = w * g;
      const int64_t count = std::min<int64_t>(g, segments - first);
      for (int64_t k = 0; k <= count; ++k) {
        condition.setSample(row, k * m, da, parent[c][first + k].slice(0, da, dim));
      }
    }
  }
  const torch::Tensor levels = torch::full({candidates * windows}, level, torch::kLong);
  // Window w starts on parent subgoal w * g, that many parent strides into the plan.
  std::vector<int> offsets;
  for (int64_t w = 0; w < windows; ++w) {
    offsets.push_back(static_cast<int>(w) * g * layout_.strides[static_cast<size_t>(level)]);
  }
  const torch::Tensor prior =
      warmPrior(request, model_, layout_.strides[static_cast<size_t>(level - 1)], offsets,
                layout_.window, candidates);
  const torch::Tensor sampled =
      sampleWith(*model_.diffusion, condition, levels, request.settings, generator, {}, prior)
          .view({candidates, windows, layout_.window, dim});
  std::vector<torch::Tensor> pieces;
  for (int64_t w = 0; w < windows; ++w) {
    const int64_t count = std::min<int64_t>(g, segments - w * g);
    // Window w starts on the subgoal window w-1 ended on: keep that state once.
    pieces.push_back(sampled.index({Slice(), w, Slice(w == 0 ? 0 : 1, count * m + 1)}));
  }
  return torch::cat(pieces, 1);
}

PlanResult RecursivePlanner::sample(const ValidatedRequest& validated, at::Generator& generator) {
  if (plannedActionDim(model_) > 0 && validated.request.warm_start.active()) {
    // The warm prior rebuilds windows from the followed plan's states and dense actions, and a
    // jumpy level's actions are not kept in a plan.
    throw std::invalid_argument(
        "warm_start: this hmd planner plans actions, which a warm start cannot rebuild for its "
        "jumpy levels; send the request without one");
  }
  if (validated.request.objective == "return") return sampleForReturn(validated, generator);
  const PlanRequest& request = validated.request;
  const int budget = request.budget_steps;
  if (budget > 0) {
    const int top = request.level > 0 ? request.level : layout_.levelFor(budget);
    return sampleForGoal(validated, top, layout_.intervalsFor(top, budget), generator);
  }
  if (request.level > 0) return sampleAtLevel(validated, request.level, generator);
  PlanResult plan = sampleAtLevel(
      validated, ponder(request.start.head<2>(), validated.goal.head<2>()), generator);
  if (!layout_.escalate_infeasible) return plan;
  for (int level = plan.start_level + 1; level <= layout_.levels() && keptFeasibility(plan) < 1.0;
       ++level) {
    PlanResult higher = sampleAtLevel(validated, level, generator);
    if (keptFeasibility(higher) > keptFeasibility(plan)) plan = std::move(higher);
  }
  return plan;
}

PlanResult RecursivePlanner::sampleAtLevel(const ValidatedRequest& validated, int top,
                                           at::Generator& generator) {
  if (layout_.goal_intervals.empty()) {
    return sampleForGoal(validated, top, layout_.top_intervals, generator);
  }
  std::vector<PlanResult> plans;
  std::vector<double> feasible;
  for (const int intervals : layout_.goal_intervals) {
    plans.push_back(sampleForGoal(validated, top, intervals, generator));
    feasible.push_back(keptFeasibility(plans.back()));
  }
  const double most = *std::max_element(feasible.begin(), feasible.end());
  size_t shortest = 0;
  while (feasible[shortest] < most - layout_.goal_interval_slack) ++shortest;
  return std::move(plans[shortest]);
}

PlanResult RecursivePlanner::sampleForGoal(const ValidatedRequest& validated, int top,
                                           int intervals, at::Generator& generator) {
  const PlanRequest& request = validated.request;
  const Eigen::VectorXd& goal = validated.goal;
  const SamplerSettings& settings = validated.settings;
  const int candidates = validated.candidates;
  const int64_t da = plannedActionDim(model_);
  Inpainting condition(candidates, layout_.window, da + obs_dim_);
  condition.set(0, da, normalizeObs(model_, request.start));
  condition.set(intervals, da, normalizeObs(model_, goal));
  const torch::Tensor top_levels = torch::full({candidates}, top, torch::kLong);
  const torch::Tensor prior =
      warmPrior(validated, model_, layout_.strides[static_cast<size_t>(top - 1)], {0},
                layout_.window, candidates);
  torch::Tensor states =
      sampleWith(*model_.diffusion, condition, top_levels, settings, generator, {}, prior)
          .slice(1, 0, intervals + 1);
  std::vector<torch::Tensor> per_level{states};
  for (int level = top - 1; level >= 1; --level) {
    states = refine(states, level, validated, generator);
    per_level.push_back(states);
  }
  std::vector<Eigen::MatrixXd> dense;
  dense.reserve(static_cast<size_t>(candidates));
  for (int64_t c = 0; c < candidates; ++c) {
    dense.push_back(toEigen(unnormalizeStates(model_, states[c])));
  }
  PlanResult result;
  const int best = pickCandidate(dense, result);
  return assemble(per_level, top, best, std::move(result));
}

PlanResult RecursivePlanner::assemble(const std::vector<torch::Tensor>& per_level, int top,
                                      int best, PlanResult result) const {
  result.start_level = top;
  for (size_t i = 0; i < per_level.size(); ++i) {
    const int level = top - static_cast<int>(i);
    result.levels.push_back({level, layout_.strides[static_cast<size_t>(level - 1)],
                             toEigen(unnormalizeStates(model_, per_level[i][best]))});
  }
  result.dense = toEigen(unnormalizeStates(model_, per_level.back()[best]));
  const int64_t da = plannedActionDim(model_);
  if (da > 0) {
    // The dense level's own actions: row t leads from dense state t to t + 1, as Diffuser's.
    const torch::Tensor dense = per_level.back()[best];
    result.actions = toEigen(model_.header.normalizer.unnormalizeColumns(
        dense.slice(0, 0, dense.size(0) - 1).slice(1, 0, da), 0));
  } else {
    result.actions = inferDenseActions(inverse_dynamics_, result.dense);
  }
  return result;
}

PlanResult RecursivePlanner::sampleForReturn(const ValidatedRequest& validated,
                                             at::Generator& generator) {
  const int candidates = validated.candidates;
  const int top = layout_.levels();
  const int64_t da = plannedActionDim(model_);
  Inpainting condition(candidates, layout_.window, da + obs_dim_);
  condition.set(0, da, normalizeObs(model_, validated.request.start));
  const torch::Tensor top_levels = torch::full({candidates}, top, torch::kLong);
  const torch::Tensor prior =
      warmPrior(validated, model_, layout_.strides.back(), {0}, layout_.window, candidates);
  torch::Tensor states = sampleWith(*model_.diffusion, condition, top_levels, validated.settings,
                                    generator, makeValueGuide(*value_, guide_, condition), prior);
  PlanResult result;
  const int best = keepMostValuable(*value_, states, result);
  // The value ranks the top level, so only the kept candidate is refined: the others' dense
  // plans would be thrown away.
  states = states.slice(0, best, best + 1);
  std::vector<torch::Tensor> per_level{states};
  for (int level = top - 1; level >= 1; --level) {
    states = refine(states, level, validated, generator);
    per_level.push_back(states);
  }
  return assemble(per_level, top, 0, std::move(result));
}

HierarchicalPlanner::HierarchicalPlanner(std::shared_ptr<const hmd_sim::SceneAdapter> scene,
                                         DiffusionModel high, DiffusionModel low,
                                         std::optional<HeadModel> inverse_dynamics, int jump,
                                         int top_intervals, SamplerSettings defaults,
                                         int candidates, std::optional<ValueModel> value,
                                         GuideSettings guide)
    : Planner(std::move(scene), high.header.obs_dim, high.header.action_dim, std::move(defaults),
              candidates),
      high_(std::move(high)),
      low_(std::move(low)),
      inverse_dynamics_(std::move(inverse_dynamics)),
      jump_(jump),
      top_intervals_(top_intervals),
      value_(std::move(value)),
      guide_(guide) {
  const int high_window = high_.levels.front().window.horizon;
  const int low_window = low_.levels.front().window.horizon;
  if (jump_ < 2 || top_intervals_ < 1 || top_intervals_ >= high_window || low_window < jump_ + 1) {
    throw std::invalid_argument("hd: expected jump >= 2, top_intervals < the high window (" +
                                std::to_string(high_window) +
                                ") and a low window of at least "
                                "jump + 1 states");
  }
  guide_.validate();
  if (value_) {
    requireValueFits(*value_, high_, WindowSpec{high_window, jump_, false}, obs_dim_,
                     "the high level");
  }
}

torch::Tensor HierarchicalPlanner::fillSegments(const torch::Tensor& raw, int64_t segments,
                                                const ValidatedRequest& request,
                                                at::Generator& generator) {
  const int64_t candidates = raw.size(0);
  const int low_window = low_.levels.front().window.horizon;
  // Both models normalise with their own statistics: the subgoals come over unnormalised.
  const torch::Tensor low_subgoals =
      low_.header.normalizer.normalizeColumns(raw, low_.header.action_dim);
  Inpainting low_condition(candidates * segments, low_window, obs_dim_);
  for (int64_t c = 0; c < candidates; ++c) {
    for (int64_t k = 0; k < segments; ++k) {
      low_condition.setSample(c * segments + k, 0, 0, low_subgoals[c][k]);
      low_condition.setSample(c * segments + k, jump_, 0, low_subgoals[c][k + 1]);
    }
  }
  std::vector<int> offsets;
  for (int64_t k = 0; k < segments; ++k) offsets.push_back(static_cast<int>(k) * jump_);
  const torch::Tensor prior = warmPrior(request, low_, 1, offsets, low_window, candidates);
  const torch::Tensor low =
      sampleWith(*low_.diffusion, low_condition, {}, request.settings, generator, {}, prior)
          .view({candidates, segments, low_window, obs_dim_});
  std::vector<torch::Tensor> pieces{low.index({Slice(), 0, Slice(0, 1)})};
  for (int64_t k = 0; k < segments; ++k) {
    pieces.push_back(low.index({Slice(), k, Slice(1, jump_ + 1)}));
  }
  return torch::cat(pieces, 1);
}

PlanResult HierarchicalPlanner::assemble(const torch::Tensor& raw, int64_t segments,
                                         const torch::Tensor& dense_n, int best,
                                         PlanResult result) const {
  result.start_level = 2;
  result.levels.push_back({2, jump_, toEigen(raw[best].slice(0, 0, segments + 1))});
  result.dense = toEigen(unnormalizeObs(low_, dense_n[best]));
  result.levels.push_back({1, 1, result.dense});
  result.actions = inferDenseActions(inverse_dynamics_, result.dense);
  return result;
}

PlanResult HierarchicalPlanner::sample(const ValidatedRequest& validated,
                                       at::Generator& generator) {
  const PlanRequest& request = validated.request;
  const SamplerSettings& settings = validated.settings;
  const int candidates = validated.candidates;
  const int high_window = high_.levels.front().window.horizon;
  const bool for_return = request.objective == "return";
  Inpainting high_condition(candidates, high_window, obs_dim_);
  high_condition.set(0, 0, normalizeObs(high_, request.start));
  // A goal pins the subgoal top_intervals; a return plan uses the whole window.
  const int64_t segments = for_return ? high_window - 1 : top_intervals_;
  if (!for_return) high_condition.set(top_intervals_, 0, normalizeObs(high_, validated.goal));
  const torch::Tensor subgoals =
      sampleWith(*high_.diffusion, high_condition, {}, settings, generator,
                 for_return ? makeValueGuide(*value_, guide_, high_condition) : SampleGuide{},
                 warmPrior(validated, high_, jump_, {0}, high_window, candidates));
  PlanResult result;
  if (for_return) {
    // The value ranks the high level, so only the kept candidate's segments are filled, and only
    // the first when the request refines just the first window (a replanning decision).
    const int best = keepMostValuable(*value_, subgoals, result);
    const torch::Tensor raw =
        unnormalizeObs(high_, subgoals.slice(0, best, best + 1).slice(1, 0, segments + 1));
    const int64_t filled = request.first_segment_only ? 1 : segments;
    const torch::Tensor dense_n = fillSegments(raw, filled, validated, generator);
    return assemble(raw, segments, dense_n, 0, std::move(result));
  }
  const torch::Tensor raw = unnormalizeObs(high_, subgoals.slice(1, 0, segments + 1));
  const torch::Tensor dense_n = fillSegments(raw, segments, validated, generator);
  std::vector<Eigen::MatrixXd> dense;
  dense.reserve(static_cast<size_t>(candidates));
  for (int64_t c = 0; c < candidates; ++c) {
    dense.push_back(toEigen(unnormalizeObs(low_, dense_n[c])));
  }
  const int best = pickCandidate(dense, result);
  return assemble(raw, segments, dense_n, best, std::move(result));
}

FlatPlanner::FlatPlanner(std::shared_ptr<const hmd_sim::SceneAdapter> scene, DiffusionModel model,
                         SamplerSettings defaults, int candidates, std::optional<ValueModel> value,
                         GuideSettings guide, std::optional<HeadModel> inverse_dynamics)
    : Planner(std::move(scene), model.header.obs_dim, model.header.action_dim, std::move(defaults),
              candidates),
      model_(std::move(model)),
      value_(std::move(value)),
      guide_(guide),
      inverse_dynamics_(std::move(inverse_dynamics)) {
  if (!model_.levels.front().window.include_actions) {
    throw std::invalid_argument("diffuser: the model must plan states and actions");
  }
  guide_.validate();
  if (value_) {
    requireValueFits(*value_, model_, WindowSpec{model_.levels.front().window.horizon, 1, true},
                     action_dim_ + obs_dim_, "the model");
  }
}

PlanResult FlatPlanner::sampleForReturn(const ValidatedRequest& validated,
                                        at::Generator& generator) {
  const int candidates = validated.candidates;
  const int horizon = model_.levels.front().window.horizon;
  const int da = action_dim_;
  Inpainting condition(candidates, horizon, da + obs_dim_);
  condition.set(0, da, normalizeObs(model_, validated.request.start));
  const torch::Tensor x =
      sampleWith(*model_.diffusion, condition, {}, validated.settings, generator,
                 makeValueGuide(*value_, guide_, condition),
                 warmPrior(validated, model_, 1, {0}, horizon, candidates, true));
  PlanResult result;
  const int best = keepMostValuable(*value_, x, result);
  const torch::Tensor plan = model_.header.normalizer.unnormalize(x);
  result.start_level = 1;
  result.dense = toEigen(plan[best].slice(1, da));
  result.levels.push_back({1, 1, result.dense});
  result.actions = toEigen(plan[best].slice(1, 0, da).slice(0, 0, horizon - 1));
  return result;
}

PlanResult FlatPlanner::sample(const ValidatedRequest& validated, at::Generator& generator) {
  if (validated.request.objective == "return") return sampleForReturn(validated, generator);
  const PlanRequest& request = validated.request;
  const Eigen::VectorXd& goal = validated.goal;
  const SamplerSettings& settings = validated.settings;
  const int candidates = validated.candidates;
  const int horizon = model_.levels.front().window.horizon;
  const int da = action_dim_;
  Inpainting condition(candidates, horizon, da + obs_dim_);
  condition.set(0, da, normalizeObs(model_, request.start));
  condition.set(horizon - 1, da, normalizeObs(model_, goal));
  const torch::Tensor x =
      sampleWith(*model_.diffusion, condition, {}, settings, generator, {},
                 warmPrior(validated, model_, 1, {0}, horizon, candidates, true));
  const torch::Tensor plan = model_.header.normalizer.unnormalize(x);
  std::vector<Eigen::MatrixXd> dense;
  for (int64_t c = 0; c < candidates; ++c) dense.push_back(toEigen(plan[c].slice(1, da)));
  PlanResult result;
  const int best = pickCandidate(dense, result);
  result.start_level = 1;
  result.levels.push_back({1, 1, dense[static_cast<size_t>(best)]});
  result.dense = dense[static_cast<size_t>(best)];
  result.actions = toEigen(plan[best].slice(1, 0, da).slice(0, 0, horizon - 1));
  return result;
}

}  // namespace hmd_planner
