#pragma once

#include <optional>

#include "hmd_planner/guidance/value_guide.h"
#include "hmd_planner/planning/planner.h"

namespace hmd_planner {

//! HM-Diffuser's level layout. Level l (1 = dense) emits states `strides[l-1]` steps apart;
//! strides have integer ratios m_l = strides[l] / strides[l-1]. Every plan window holds
//! `window` states. A top-level plan at level l puts the start at index 0 and the goal at index
//! `top_intervals`, spanning top_intervals x strides[l-1] steps. Refining level l+1 into level l
//! pins consecutive parent subgoals at indices 0, m, 2m, ... of a window, g = (window-1)/m
//! parent segments per window, all windows of a level in one batched call; each refined segment
//! starts and ends exactly on its parent subgoals and the dense plan is contiguous.
struct LevelLayout {
  std::vector<int> strides{1, 5, 15};
  int top_intervals = 26;
  int window = 28;
  //! Goal plans without a budget try these top intervals (ascending, each in [1, top_intervals])
  //! and keep the shortest plan whose share of feasible steps is within `goal_interval_slack` of
  //! the most feasible one's: a span long enough for the farthest goal otherwise makes every near
  //! goal's plan take all of it (D4RL's Maze2D score counts the steps spent at the goal). The
  //! network must have learned goals pinned at these indices (its recipe's level `conditions`):
  //! one that saw only top_intervals plans worse at the others. Empty: top_intervals alone.
  std::vector<int> goal_intervals;
  double goal_interval_slack = 0.0;
  //! A goal plan that starts where the depth head chose (no forced level, no budget) and whose
  //! kept plan has a step the scene refuses is planned again one level up, up to the top, and
  //! the more feasible plan kept (the lower one on a tie). The depth head sees only the start
  //! and goal positions, so a goal near by straight line and far by path (across a wall) gets a
  //! level whose span cannot go round.
  bool escalate_infeasible = false;

  int levels() const { return static_cast<int>(strides.size()); }
  int ratio(int level) const { return strides[level] / strides[level - 1]; }  // level >= 1
  int segmentsPerWindow(int level) const { return (window - 1) / ratio(level); }
  int span(int level) const { return top_intervals * strides[level - 1]; }
  //! The lowest level whose full span covers `budget_steps` (the top level if none does).
  int levelFor(int budget_steps) const;
  //! Top-plan intervals at `level` for a budget: ceil(budget / stride), in [1, top_intervals].
  int intervalsFor(int level, int budget_steps) const;
  //! Throws std::invalid_argument unless strides start at 1, grow by integer ratios, every
  //! level fits at least one parent segment per window and goal_intervals ascend within
  //! [1, top_intervals] with a slack in [0, 1].
  void validate() const;
};

//! The recursive HM-Diffuser: ONE level-conditioned model for every level, an optional APP
//! depth predictor choosing the start level, and an optional inverse-dynamics head for actions.
class RecursivePlanner : public Planner {
 public:
  //! With a value head, objective "return" samples the top level from the start with value
  //! guidance, refines every candidate down to the dense level by inpainting as for goals, and
  //! keeps the candidate whose top-level window the value ranks highest. The value must score
  //! the top level's windows: `window` observations `strides.back()` steps apart, on the model's
  //! schedule (std::invalid_argument otherwise). A model whose windows hold actions beside the
  //! observations (every level's alike; its value head's windows hold them too) plans them: the
  //! plan's actions are the dense level's own, not the inverse-dynamics head's, and a warm start
  //! is refused (a plan keeps no jumpy level's actions to rebuild).
  RecursivePlanner(std::shared_ptr<const hmd_sim::SceneAdapter> scene, DiffusionModel diffusion,
                   std::optional<HeadModel> depth, std::optional<HeadModel> inverse_dynamics,
                   LevelLayout layout, SamplerSettings defaults, int candidates,
                   std::optional<ValueModel> value = {}, GuideSettings guide = {});

  std::string kind() const override { return "hmd"; }
  int levels() const override { return layout_.levels(); }
  //! A budget puts the goal at index intervalsFor(level, budget) of the top window instead of
  //! top_intervals, at the forced level or else at levelFor(budget).
  bool sizesPlan() const override { return true; }
  bool maximisesReturn() const override { return value_.has_value(); }
  const HeadModel* inverseDynamics() const override {
    return inverse_dynamics_ ? &*inverse_dynamics_ : nullptr;
  }

  const LevelLayout& layout() const { return layout_; }
  //! The level APP picks for a start and goal position (the top level without a predictor).
  int ponder(const Eigen::Vector2d& start, const Eigen::Vector2d& goal);

 private:
  PlanResult sample(const ValidatedRequest& request, at::Generator& generator) override;
  //! A goal plan from level `top`: at top_intervals, or the shortest of goal_intervals' spans
  //! as feasible as the best.
  PlanResult sampleAtLevel(const ValidatedRequest& request, int top, at::Generator& generator);
  //! A goal plan from level `top` with the goal pinned at top-window index `intervals`.
  PlanResult sampleForGoal(const ValidatedRequest& request, int top, int intervals,
                           at::Generator& generator);
  PlanResult sampleForReturn(const ValidatedRequest& request, at::Generator& generator);
  //! Refines parent states [C, Np, D] (normalised) at `level` with the request's settings and
  //! warm start; first_segment_only keeps one window.
  torch::Tensor refine(const torch::Tensor& parent, int level, const ValidatedRequest& request,
                       at::Generator& generator);
  //! The plan of candidate `best` from its per-level states (normalised, top level first).
  PlanResult assemble(const std::vector<torch::Tensor>& per_level, int top, int best,
                      PlanResult result) const;

  DiffusionModel model_;
  std::optional<HeadModel> depth_;
  std::optional<HeadModel> inverse_dynamics_;
  LevelLayout layout_;
  std::optional<ValueModel> value_;
  GuideSettings guide_;
};

//! Hierarchical Diffuser: a jumpy high-level model (stride `jump`, top_intervals + 1 states) and
//! a dense low-level model of jump + 1 states per subgoal pair, all segments in one call.
class HierarchicalPlanner : public Planner {
 public:
  //! With a value head of the high model's windows (its horizon, observations `jump` steps
  //! apart, no actions), objective "return" samples the whole high window from the start with
  //! value guidance, fills every segment with the low model and keeps the candidate the value
  //! ranks highest (std::invalid_argument for a head of other windows or another schedule).
  HierarchicalPlanner(std::shared_ptr<const hmd_sim::SceneAdapter> scene, DiffusionModel high,
                      DiffusionModel low, std::optional<HeadModel> inverse_dynamics, int jump,
                      int top_intervals, SamplerSettings defaults, int candidates,
                      std::optional<ValueModel> value = {}, GuideSettings guide = {});

  std::string kind() const override { return "hd"; }
  int levels() const override { return 2; }
  bool maximisesReturn() const override { return value_.has_value(); }
  const HeadModel* inverseDynamics() const override {
    return inverse_dynamics_ ? &*inverse_dynamics_ : nullptr;
  }

 private:
  PlanResult sample(const ValidatedRequest& request, at::Generator& generator) override;
  //! The low model's dense states [C, segments * jump + 1, D] (its normalisation) between
  //! consecutive subgoals of `raw` [C, >= segments + 1, D] (unnormalised).
  torch::Tensor fillSegments(const torch::Tensor& raw, int64_t segments,
                             const ValidatedRequest& request, at::Generator& generator);
  //! The plan of candidate `best`: subgoals `raw` (unnormalised) and dense states `dense_n`.
  PlanResult assemble(const torch::Tensor& raw, int64_t segments, const torch::Tensor& dense_n,
                      int best, PlanResult result) const;

  DiffusionModel high_;
  DiffusionModel low_;
  std::optional<HeadModel> inverse_dynamics_;
  int jump_;
  int top_intervals_;
  std::optional<ValueModel> value_;
  GuideSettings guide_;
};

//! Diffuser: one flat model over the whole horizon (states and actions), start and goal
//! inpainted; the plan's own action channels are returned as its actions.
class FlatPlanner : public Planner {
 public:
  //! With a value head, objective "return" samples the start-conditioned batch with value
  //! guidance and keeps the most valuable candidate (Diffuser's locomotion planning); the value
  //! must score the model's windows on its schedule (std::invalid_argument otherwise).
  //! An inverse-dynamics head is optional: the plan carries its own actions, the head serves the
  //! IDM controller.
  FlatPlanner(std::shared_ptr<const hmd_sim::SceneAdapter> scene, DiffusionModel model,
              SamplerSettings defaults, int candidates, std::optional<ValueModel> value = {},
              GuideSettings guide = {}, std::optional<HeadModel> inverse_dynamics = {});

  std::string kind() const override { return "diffuser"; }
  int levels() const override { return 1; }
  bool maximisesReturn() const override { return value_.has_value(); }
  const HeadModel* inverseDynamics() const override {
    return inverse_dynamics_ ? &*inverse_dynamics_ : nullptr;
  }

 private:
  PlanResult sample(const ValidatedRequest& request, at::Generator& generator) override;
  PlanResult sampleForReturn(const ValidatedRequest& request, at::Generator& generator);
  DiffusionModel model_;
  std::optional<ValueModel> value_;
  GuideSettings guide_;
  std::optional<HeadModel> inverse_dynamics_;
};

}  // namespace hmd_planner
