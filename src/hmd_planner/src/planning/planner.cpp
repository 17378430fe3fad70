#include "hmd_planner/planning/planner.h"

#include <c10/core/InferenceMode.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace hmd_planner {

torch::Tensor sampleWith(GaussianDiffusion& diffusion, const Inpainting& condition,
                         const torch::Tensor& level, const SamplerSettings& settings,
                         at::Generator& generator, const SampleGuide& guide) {
  if (settings.sampler == "ddpm") return diffusion.sampleDdpm(condition, level, generator, guide);
  return diffusion.sampleDdim(condition, level, settings.steps, settings.eta, generator, guide);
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

ValidatedRequest Planner::validate(const PlanRequest& request) const {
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
