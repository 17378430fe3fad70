#pragma once

#include <ATen/core/Generator.h>

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "hmd_planner/planning/planner.h"
#include "hmd_planner/planning/trained_models.h"
#include "hmd_pte/bridge_check.h"
#include "hmd_pte/pte_config.h"
#include "hmd_pte/target_index.h"
#include "hmd_sim/scene_adapter.h"

namespace hmd_pte {

//! The networks PTE needs, from one directory: `stitcher/` (a Diffuser over fixed-length
//! observation windows of D0), `inverse_dynamics/` (labels the bridge's actions) and, for scenes
//! whose reward is not a function of the states (locomotion), `reward/` (r(s, a), labels the
//! bridge's rewards).
struct StitchModels {
  hmd_planner::DiffusionModel stitcher;
  hmd_planner::HeadModel inverse_dynamics;
  std::optional<hmd_planner::HeadModel> reward;  //!< present when `reward/` exists
  int horizon = 0;                               //!< bridge window length
};

//! Loads and cross-checks the models: same scene, same observation and action sizes, a
//! stitcher with one unconditioned observation-only stride-1 window. Throws
//! hmd_planner::ModelError naming the file and the field.
StitchModels loadStitchModels(const std::string& dir);

//! Why stitches of a batch were kept or refused.
struct StitchCounts {
  int64_t attempted = 0;
  int64_t accepted = 0;
  int64_t no_target = 0;  //!< no target head within delta of the bridge
  int64_t wall = 0;       //!< the refined bridge leaves free space
  int64_t step = 0;       //!< the refined bridge moves further in a step than the dynamics allow
  //! Sum over the stitches a round keeps of the first bridge's distance to state k (added by
  //! the round, which may drop stitches of its last batch once the budget is met).
  double gap_sum = 0.0;
  double denoise_seconds = 0.0;
  double seconds = 0.0;

  StitchCounts& operator+=(const StitchCounts& other);
};

//! A stitched trajectory and the distance of its first bridge's end to the target state k.
struct StitchedTrajectory {
  hmd_sim::TrajectoryRecord trajectory;
  double gap = 0.0;
};

//! One PTE stitch, batched: for each source, a bridge from its last state; the reachability
//! filter on the target index; a uniform choice of target and its state k closest to the
//! bridge; a refined bridge pinned to the source's last state and the target's first k + 1
//! states; actions from inverse dynamics; rewards from the scene against the target's goal, or
//! (scenes without a state reward) the source's and target's recorded rewards around the reward
//! head's labels of the bridge; source || bridge || target, ending as the target ended
//! (terminated / truncated). Both denoising passes of a batch are one call each.
class Stitcher {
 public:
  //! max_step: see StitchConfig; the caller resolves 0 to the value derived from D0. The scene
  //! gives the reach dimensions, the bridge check, the control period (velocities of smoothed
  //! bridges are position differences over it) and the reward labels.
  //! `reach_scale`: per reach dimension, for the bridge check's steps (empty: raw units; see
  //! StitchConfig::normalize_reach).
  Stitcher(StitchModels models, std::shared_ptr<const hmd_sim::SceneAdapter> scene,
           const StitchConfig& config, double max_step, std::vector<double> reach_scale = {});

  //! Stitches every source once. Kept trajectories come back in source order, with parent_ids
  //! {source id, target id} and their bridge gap; the caller sets id, round and seed.
  std::vector<StitchedTrajectory> stitchBatch(
      const std::vector<const hmd_sim::TrajectoryRecord*>& sources,
      const std::vector<hmd_sim::TrajectoryRecord>& targets, const TargetIndex& index,
      std::mt19937_64& rng, at::Generator& generator, StitchCounts& counts);

  int horizon() const { return models_.horizon; }
  const StitchConfig& config() const { return config_; }
  const BridgeCheck& bridgeCheck() const { return check_; }

 private:
  //! Denoises [B, horizon, obs] with the pinned entries; returns unnormalised observations.
  torch::Tensor sampleBridges(const hmd_planner::Inpainting& condition, at::Generator& generator,
                              StitchCounts& counts);
  //! Chooses a target among the hits as c uniform draws from T followed by the filter would;
  //! -1 when none of the c draws is reachable.
  int chooseHit(const std::vector<TargetHit>& hits, int64_t targets, std::mt19937_64& rng) const;
  torch::Tensor normalizeObs(const float* obs, int rows) const;
  //! Smooths the reach dimensions of the free rows [1, rows - 1) of a bridge path and rewrites
  //! the velocities that belong to them.
  void smoothPath(std::vector<float>& path) const;
  //! The reward head's r(s, a) for every (bridge state, bridge action) pair, in path order.
  std::vector<float> bridgeRewards(const std::vector<std::vector<float>>& paths,
                                   const float* actions) const;

  StitchModels models_;
  std::shared_ptr<const hmd_sim::SceneAdapter> scene_;
  std::vector<int> reach_dims_;
  std::vector<std::pair<int, int>> velocity_of_position_;
  StitchConfig config_;
  BridgeCheck check_;
  hmd_planner::SamplerSettings sampler_;
  int obs_dim_;
  int action_dim_;
  double dt_;
  //! Where free bridge states are clamped: the intersection of the scene's observation bounds
  //! and state box, each when its option is set (empty when neither is).
  std::vector<float> clamp_low_;
  std::vector<float> clamp_high_;
};

}  // namespace hmd_pte
