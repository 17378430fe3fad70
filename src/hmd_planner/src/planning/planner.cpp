#include "hmd_planner/planning/planner.h"

#include <c10/core/InferenceMode.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace hmd_planner {
namespace {

// `rows` rows of `m` from fractional row `first` on, one row apart: linear between rows, the last
// row held past the end (a plan that ran out has arrived).
Eigen::MatrixXd shiftedRows(const Eigen::MatrixXd& m, double first, int rows) {
  Eigen::MatrixXd out(rows, m.cols());
  const double last = static_cast<double>(m.rows() - 1);
  for (int i = 0; i < rows; ++i) {
    const double at = std::min(first + i, last);
    const auto below = static_cast<Eigen::Index>(std::floor(at));
    const Eigen::Index above = std::min<Eigen::Index>(below + 1, m.rows() - 1);
    const double w = at - static_cast<double>(below);
    out.row(i) = (1.0 - w) * m.row(below) + w * m.row(above);
  }
  return out;
}

void requireWarmStart(const WarmStart& warm, int obs_dim, int action_dim) {
  if (std::isnan(warm.noise) || warm.noise < 0.0 || warm.noise > 1.0) {
    throw std::invalid_argument("warm_start.noise: expected 0 (off) to 1, got " +
                                std::to_string(warm.noise));
  }
  if (!warm.active()) return;
  if (warm.steps_executed < 0) {
    throw std::invalid_argument("warm_start.steps_executed: expected >= 0, got " +
                                std::to_string(warm.steps_executed));
  }
  if (warm.levels.empty()) {
    throw std::invalid_argument("warm_start.levels: expected the previous plan's levels, got none");
  }
  for (size_t i = 0; i < warm.levels.size(); ++i) {
    const PlanLevelResult& level = warm.levels[i];
    const std::string where = "warm_start.levels[" + std::to_string(i) + "]";
    if (level.stride < 1) throw std::invalid_argument(where + ".stride: expected >= 1");
    if (level.states.rows() < 1 || level.states.cols() != obs_dim || !level.states.allFinite()) {
      throw std::invalid_argument(
          where + ".states: expected finite rows of " + std::to_string(obs_dim) + " values, got " +
          std::to_string(level.states.rows()) + " x " + std::to_string(level.states.cols()));
    }
  }
  if (warm.actions.size() > 0 && (warm.actions.cols() != action_dim || !warm.actions.allFinite())) {
    throw std::invalid_argument("warm_start.actions: expected finite rows of " +
                                std::to_string(action_dim) + " values or none, got " +
                                std::to_string(warm.actions.cols()) + " columns");
  }
}

}  // namespace

torch::Tensor sampleWith(GaussianDiffusion& diffusion, const Inpainting& condition,
                         const torch::Tensor& level, const SamplerSettings& settings,
                         at::Generator& generator, const SampleGuide& guide,
                         const torch::Tensor& prior) {
  SampleStart start;
  int steps = settings.steps;
  if (prior.defined() && settings.warm_noise > 0.0) {
    const int n = diffusion.config().n_steps;
    const int span = std::clamp(static_cast<int>(std::lround(settings.warm_noise * n)), 1, n);
    start = {prior, span - 1};
    steps = std::clamp(static_cast<int>(std::lround(settings.warm_noise * steps)), 1, span);
  }
  if (settings.sampler == "ddpm") {
    return diffusion.sampleDdpm(condition, level, generator, guide, start);
  }
  return diffusion.sampleDdim(condition, level, steps, settings.eta, generator, guide, start);
}

std::optional<Eigen::MatrixXd> WarmStart::window(int stride, int offset_steps, int rows) const {
  for (const PlanLevelResult& level : levels) {
    if (level.stride != stride) continue;
    const double first = static_cast<double>(steps_executed + offset_steps) / stride;
    return shiftedRows(level.states, first, rows);
  }
  return std::nullopt;
}

std::optional<Eigen::MatrixXd> WarmStart::actionWindow(int offset_steps, int rows) const {
  if (actions.rows() == 0) return std::nullopt;
  return shiftedRows(actions, steps_executed + offset_steps, rows);
}

Eigen::MatrixXd toEigen(const torch::Tensor& states) {
  const torch::Tensor s = states.to(torch::kFloat64).contiguous();
  Eigen::MatrixXd out(s.size(0), s.size(1));
  const auto a = s.accessor<double, 2>();
  for (int64_t i = 0; i < s.size(0); ++i) {
    for (int64_t j = 0; j < s.size(1); ++j) out(i, j) = a[i][j];
  }
  return out;
}

torch::Tensor toTensor(const Eigen::VectorXd& v) {
  std::vector<float> data(v.data(), v.data() + v.size());
  return torch::tensor(data);
}

Planner::Planner(std::shared_ptr<const hmd_sim::SceneAdapter> scene, int obs_dim, int action_dim,
                 SamplerSettings defaults, int candidates)
    : scene_(std::move(scene)),
      obs_dim_(obs_dim),
      action_dim_(action_dim),
      defaults_(std::move(defaults)),
      candidates_(candidates) {}

PlanResult Planner::plan(const PlanRequest& request) {
  const auto started = std::chrono::steady_clock::now();
  const ValidatedRequest validated = validate(request);
  // Inference mode also skips autograd's version counting and view tracking, which is a large
  // share of the cost of the small tensors a replanning decision is made of.
  c10::InferenceMode inference;
  at::Generator generator = makeGenerator(request.seed);
  PlanResult result = sample(validated, generator);
  result.feasibility = feasibility(result.dense);
  // A return plan has no goal, so no budget sized it (and no route keeper may follow it).
  result.sized = sizesPlan() && request.objective != "return";
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

torch::Tensor Planner::warmPrior(const ValidatedRequest& request, const DiffusionModel& model,
                                 int stride, const std::vector<int>& offsets, int rows,
                                 int64_t candidates, bool with_actions) const {
  const WarmStart& warm = request.request.warm_start;
  if (!warm.active()) return {};
  std::vector<torch::Tensor> windows;
  for (const int offset : offsets) {
    std::optional<Eigen::MatrixXd> states = warm.window(stride, offset, rows);
    if (!states) return {};
    if (!with_actions) {
      windows.push_back(
          model.header.normalizer.normalizeColumns(rowsAsTensor(*states), model.header.action_dim));
      continue;
    }
    std::optional<Eigen::MatrixXd> actions = warm.actionWindow(offset, rows);
    if (!actions) return {};
    Eigen::MatrixXd joined(rows, actions->cols() + states->cols());
    joined << *actions, *states;
    windows.push_back(model.header.normalizer.normalize(rowsAsTensor(joined)));
  }
  // Every candidate starts from the same prior; their noise sets them apart.
  return torch::stack(windows).repeat({candidates, 1, 1});
}

ValidatedRequest Planner::validate(const PlanRequest& request) const {
  requireWarmStart(request.warm_start, obs_dim_, action_dim_);
  const bool maximise = request.objective == "return";
  if (maximise && !maximisesReturn()) {
    throw std::invalid_argument(
        "objective: 'return' (maximise return) needs a value head, which this " + kind() +
        " planner has none of (planner.yaml field 'value'); it serves 'goal'");
  }
  if (!maximise && !request.objective.empty() && request.objective != "goal") {
    throw std::invalid_argument("objective: expected 'goal' or 'return', got '" +
                                request.objective + "'");
  }
  hmd_sim::requireFiniteVector(request.start, obs_dim_, "start");
  if (maximise) {
    scene_->requireValidStart(request.start, "start");
    if (request.level != -1 && request.level != 1) {
      throw std::invalid_argument("level: expected -1 or 1 for objective 'return'");
    }
    if (request.budget_steps != 0) {
      throw std::invalid_argument("budget_steps: expected 0 for objective 'return'");
    }
    return {request, Eigen::VectorXd::Zero(obs_dim_), resolveSettings(request),
            resolveCandidates(request)};
  }
  if (!scene_->hasGoal()) scene_->requireValidGoal(request.goal, "goal");
  if (request.goal.size() != 2 && request.goal.size() != obs_dim_) {
    throw std::invalid_argument("goal: expected 2 (x, y) or " + std::to_string(obs_dim_) +
                                " values, got " + std::to_string(request.goal.size()));
  }
  hmd_sim::requireFiniteVector(request.goal, static_cast<int>(request.goal.size()), "goal");
  // The scene's own checks, so the planner and the simulator refuse the same positions.
  scene_->requireValidStart(request.start, "start");
  scene_->requireValidGoal(request.goal, "goal");
  if (request.level != -1 && (request.level < 1 || request.level > levels())) {
    throw std::invalid_argument("level: " + std::to_string(request.level) +
                                " is out of range, expected -1 (automatic) or 1.." +
                                std::to_string(levels()));
  }
  ValidatedRequest validated{request, Eigen::VectorXd::Zero(obs_dim_), resolveSettings(request),
                             resolveCandidates(request)};
  if (request.budget_steps < 0) throw std::invalid_argument("budget_steps: must be >= 0");
  if (request.budget_steps > 0 && !sizesPlan()) {
    throw std::invalid_argument("budget_steps: the " + kind() +
                                " planner plans a fixed horizon, expected 0");
  }
  validated.goal.head(request.goal.size()) = request.goal;
  return validated;
}

SamplerSettings Planner::resolveSettings(const PlanRequest& request) const {
  SamplerSettings settings = defaults_;
  if (!request.sampler.empty()) settings.sampler = request.sampler;
  if (settings.sampler != "ddim" && settings.sampler != "ddpm") {
    throw std::invalid_argument("sampler: '" + settings.sampler +
                                "' is unknown, expected ddim or ddpm");
  }
  if (request.steps < 0) throw std::invalid_argument("steps: must be >= 0");
  if (request.steps > 0) settings.steps = request.steps;
  if (std::isnan(request.eta) || request.eta > 1.0) {
    throw std::invalid_argument("eta: expected a negative value (the planner's default) or 0..1");
  }
  if (request.eta >= 0.0) settings.eta = request.eta;
  settings.warm_noise = request.warm_start.noise;
  return settings;
}

int Planner::resolveCandidates(const PlanRequest& request) const {
  if (request.candidates < 0 || request.candidates > 256) {
    throw std::invalid_argument("candidates: expected 0 (default) to 256");
  }
  return request.candidates > 0 ? request.candidates : candidates_;
}

int Planner::pickCandidate(const std::vector<Eigen::MatrixXd>& dense, PlanResult& result) const {
  int best = 0;
  double best_feasibility = -1.0;
  double best_length = 0.0;
  result.candidate_feasibility.clear();
  result.candidate_cost.clear();
  for (size_t c = 0; c < dense.size(); ++c) {
    const double f = feasibility(dense[c]);
    const double length = scene_->planCost(dense[c]);
    result.candidate_feasibility.push_back(f);
    result.candidate_cost.push_back(length);
    if (f > best_feasibility + 1e-12 ||
        (std::abs(f - best_feasibility) <= 1e-12 && length < best_length)) {
      best = static_cast<int>(c);
      best_feasibility = f;
      best_length = length;
    }
  }
  return best;
}

}  // namespace hmd_planner
