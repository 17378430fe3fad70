#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hmd_planner/diffusion/gaussian_diffusion.h"
#include "hmd_planner/planning/trained_models.h"
#include "hmd_sim/scene_adapter.h"

namespace hmd_planner {

//! How a plan is denoised.
struct SamplerSettings {
  std::string sampler = "ddim";  //!< "ddim" or "ddpm"
  int steps = 20;                //!< DDIM steps (DDPM always runs every step)
  double eta = 0.0;              //!< DDIM noise (0: deterministic given the initial noise)
  double warm_noise = 0.0;       //!< WarmStart::noise of the request; 0: from pure noise
};

//! Draws one batch of trajectories with the configured sampler (guided when `guide` is set).
//! With a `prior` (normalised, the condition's shape) and settings.warm_noise > 0 it warm-starts:
//! the prior is noised to step s = round(warm_noise * n_steps) - 1 (at least 0) and denoised from
//! there down, by DDIM in round(warm_noise * steps) steps (at least 1: the same step density as a
//! cold plan) or by DDPM over every step from s.
torch::Tensor sampleWith(GaussianDiffusion& diffusion, const Inpainting& condition,
                         const torch::Tensor& level, const SamplerSettings& settings,
                         at::Generator& generator, const SampleGuide& guide = {},
                         const torch::Tensor& prior = {});

//! One level of a plan (unnormalised states, one per row).
struct PlanLevelResult {
  int level = 1;
  int stride = 1;
  Eigen::MatrixXd states;
};

//! A replanning decision's warm start: the previous plan, how far the agent followed it and how
//! much of the diffusion schedule is run again. Each window a planner samples whose stride one
//! of the previous plan's levels has starts from that level shifted by the steps executed (rows
//! interpolated at fractional offsets, the last row held past the end), re-noised; windows of
//! other strides start from noise.
struct WarmStart {
  std::vector<PlanLevelResult> levels;  //!< the previous plan's PlanResult::levels
  Eigen::MatrixXd actions;              //!< its PlanResult::actions (Diffuser's windows hold them)
  int steps_executed = 0;               //!< steps since the previous plan began
  double noise = 0.0;  //!< share of the schedule run again, in (0, 1]; 0: no warm start

  bool active() const { return noise > 0.0; }
  //! `rows` states of the previous plan's level of `stride`, the first `offset_steps` steps after
  //! the executed ones; nullopt when no level has that stride.
  std::optional<Eigen::MatrixXd> window(int stride, int offset_steps, int rows) const;
  //! The same rows of its actions (dense, stride 1); nullopt without actions.
  std::optional<Eigen::MatrixXd> actionWindow(int offset_steps, int rows) const;
};

struct PlanRequest {
  Eigen::VectorXd start;  //!< full observation (Maze2D: x, y, vx, vy)
  Eigen::VectorXd goal;   //!< goal position (x, y) or a full observation
  //! "goal" (or empty): reach `goal`, inpainted; "return": maximise return, sampled with value
  //! guidance and ranked by value (planners with a value head; `goal` is ignored).
  std::string objective;
  int level = -1;  //!< start level; -1: Adaptive Plan Pondering (or the top level)
  uint64_t seed = 0;
  std::string sampler;  //!< empty: the planner's default
  int steps = 0;        //!< 0: the planner's default
  //! DDIM noise: < 0 the planner's default; 0 deterministic, 1 DDPM's posterior variance.
  double eta = -1.0;
  int candidates = 0;               //!< 0: the planner's default; > 1 keeps the most feasible
  bool first_segment_only = false;  //!< replanning: refine only the first window of each level
  //! > 0: reach the goal in about this many steps (planners that size their plan, see
  //! Planner::sizesPlan); 0: the start level's full span.
  int budget_steps = 0;
  WarmStart warm_start;  //!< replanning from the previous plan; inactive by default
};

struct PlanResult {
  std::vector<PlanLevelResult> levels;  //!< coarse -> fine; the last is dense
  Eigen::MatrixXd dense;                //!< dense states, first = start, one row per step
  Eigen::MatrixXd actions;              //!< (rows - 1) x action_dim, or empty without a head
  int start_level = 1;
  double feasibility = 1.0;  //!< share of dense steps the scene accepts (planFeasibility)
  //! Every candidate's planFeasibility and planCost, in batch order: the kept plan is the most
  //! feasible, the cheapest among equally feasible ones.
  std::vector<double> candidate_feasibility;
  std::vector<double> candidate_cost;
  //! Objective "return": every candidate's value (discounted return-to-go), in batch order; the
  //! kept plan is the most valuable.
  std::vector<double> candidate_value;
  bool sized = false;  //!< from a planner that sizes its plans (route keeping applies)
  double seconds = 0.0;
};

//! A request after validation, with the planner's defaults filled in.
struct ValidatedRequest {
  PlanRequest request;
  Eigen::VectorXd goal;  //!< full observation (velocity 0 when only a position was given)
  SamplerSettings settings;
  int candidates = 1;
};

//! Diffuser, HD and HM-Diffuser behind one interface.
class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string kind() const = 0;
  virtual int levels() const = 0;
  //! Whether the planner honours PlanRequest::budget_steps (the others plan a fixed horizon).
  virtual bool sizesPlan() const { return false; }
  //! Whether it serves the objective "return" (a value head guides its sampling).
  virtual bool maximisesReturn() const { return false; }
  //! Its inverse-dynamics head (planner.yaml field 'inverse_dynamics'), nullptr without one: the
  //! IDM controller's model.
  virtual const HeadModel* inverseDynamics() const { return nullptr; }
  //! Validates, then samples without gradients from a generator seeded by the request, and
  //! fills feasibility and timing. Throws std::invalid_argument naming the field for a bad
  //! request (wrong dims, NaN, start or goal the scene refuses (Maze2D: in a wall or off the map; a
  //! goal where the scene has none), level out of range, unknown sampler, a budget for a planner
  //! that cannot size its plan).
  PlanResult plan(const PlanRequest& request);
  //! The scene family's adapter (validation, feasibility, evaluation episodes).
  const hmd_sim::SceneAdapter& scene() const { return *scene_; }
  const std::shared_ptr<const hmd_sim::SceneAdapter>& sceneAdapter() const { return scene_; }
  //! What a request's empty sampler, steps 0, eta < 0 and candidates 0 resolve to.
  const SamplerSettings& defaultSettings() const { return defaults_; }
  int defaultCandidates() const { return candidates_; }
  //! The sampler settings and candidate count a request runs with, its unset fields taking the
  //! defaults above. Throws std::invalid_argument naming a bad sampler, steps, eta or candidates.
  SamplerSettings resolveSettings(const PlanRequest& request) const;
  int resolveCandidates(const PlanRequest& request) const;
  int obsDim() const { return obs_dim_; }
  int actionDim() const { return action_dim_; }

 protected:
  Planner(std::shared_ptr<const hmd_sim::SceneAdapter> scene, int obs_dim, int action_dim,
          SamplerSettings defaults, int candidates);

  //! Levels, dense states, actions and start level of the best of `candidates` samples.
  virtual PlanResult sample(const ValidatedRequest& request, at::Generator& generator) = 0;
  ValidatedRequest validate(const PlanRequest& request) const;
  //! The scene's plan feasibility (Maze2D: share of segments clear of walls).
  double feasibility(const Eigen::MatrixXd& dense) const { return scene_->planFeasibility(dense); }
  //! Index of the best candidate: most feasible, then the scene's lowest plan cost (Maze2D: the
  //! shortest); records every candidate's feasibility and cost in `result`.
  int pickCandidate(const std::vector<Eigen::MatrixXd>& dense, PlanResult& result) const;
  //! The warm-start prior of `candidates` x `offsets` windows of `rows` states `stride` steps
  //! apart (row c * offsets + w starts `offsets[w]` steps after the executed ones), normalised
  //! for `model` ([B, rows, channels], with actions first when `with_actions`); undefined when
  //! the request has no active warm start or its previous plan no level of that stride.
  torch::Tensor warmPrior(const ValidatedRequest& request, const DiffusionModel& model, int stride,
                          const std::vector<int>& offsets, int rows, int64_t candidates,
                          bool with_actions = false) const;

  std::shared_ptr<const hmd_sim::SceneAdapter> scene_;
  int obs_dim_;
  int action_dim_;
  SamplerSettings defaults_;
  int candidates_;
};

//! Loads `<dir>/planner.yaml` (kind: diffuser | hd | hmd) and the model directories it names.
//! Throws ModelError naming the file and field. `inference` overrides the file's optional
//! `inference: auto | eager | lean` (the U-Net forward its samplers call; default auto).
std::unique_ptr<Planner> loadPlanner(const std::string& dir,
                                     std::optional<InferencePath> inference = std::nullopt);

//! Rows of a [N, D] tensor as an Eigen matrix.
Eigen::MatrixXd toEigen(const torch::Tensor& states);
//! An Eigen vector as a float tensor [D].
torch::Tensor toTensor(const Eigen::VectorXd& v);

}  // namespace hmd_planner
