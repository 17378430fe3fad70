#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

namespace hmd_pte {

//! Where a round draws its sources S and targets T from (D0 = base set, D(r-1) = previous round).
enum class Strategy {
  kLinear,       //!< S = D(r-1), T = D0: lengths grow by about one base trajectory per round
  kExponential,  //!< S = T = D(r-1): lengths about double every round
};
Strategy parseStrategy(const std::string& text);
std::string toString(Strategy strategy);

//! How one stitch is made. Distances are in the scene's reach dimensions (Maze2D: x, y).
struct StitchConfig {
  //! Reachability threshold: a target is a candidate when one of its first max_prefix + 1
  //! positions lies within delta of a bridge position.
  double delta = 0.5;
  //! c: targets drawn from T per stitch before the reachability filter, as in the paper. The
  //! index answers the filter exactly, so drawing c is simulated by its hit count; 0 considers
  //! every target of T (the limit c -> infinity).
  int candidates = 0;
  //! The bridge window starts with the source's last source_context states (the paper's "last
  //! state" is 1); more context carries the source's heading into the bridge, so its first free
  //! state continues the motion instead of jumping.
  int source_context = 4;
  //! The refined bridge pins the target's first k + 1 states at its tail, k <= max_prefix.
  int max_prefix = 15;
  //! The closest approach must lie at bridge index >= this, so a bridge travels before joining.
  int min_bridge_index = 20;
  //! Largest position change between consecutive states a bridge may have; 0 derives it from D0
  //! (its largest step times step_margin).
  double max_step = 0.0;
  double step_margin = 1.25;
  //! Measure reachability (delta) and steps (max_step) in units of D0's spread per reach
  //! dimension (1 / its standard deviation): the normalised full-state distance of scenes whose
  //! reach dimensions are the whole observation (locomotion), where angles and velocities differ
  //! in scale by orders of magnitude. False: raw units (Maze2D's metres).
  bool normalize_reach = false;
  //! Project each sampled bridge state onto the scene's observation bounds (Env::
  //! observationBounds) before the check, as the env clips its own observations. Walker2d's
  //! observation clips velocities at +-10 and 39% of its D0 states sit exactly on that clip, so
  //! the sampler's bridges overshoot it by noise and the check would refuse them as states the
  //! scene never shows. False: bridges are checked as sampled (Maze2D, hopper's committed rounds).
  bool clip_to_observation_bounds = false;
  //! Project each sampled bridge state onto the scene's state box (SceneAdapter::stateBox:
  //! locomotion's joint ranges and velocity clip) before the check, as MuJoCo's limit constraints
  //! hold a joint at its range's end; with clip_to_observation_bounds, onto both. Alone it took
  //! walker2d-medium's round 1 from 13% to 35% of the stitches tried: most of the remaining
  //! refusals were the ends, the data's own states (check_end_states; docs/pte-locomotion.md).
  bool clip_to_state_box = false;
  //! Refuse a stitch whose source's last or target's first state fails the scene's check
  //! (SceneAdapter::stateFits). Those are the data's own states, and the check can disagree with
  //! the data: 42% of walker2d-medium's D0 segments start or end with a foot past its +-45 deg
  //! stop by more than the check's tolerance (MuJoCo's soft limits let it pass by up to 0.69
  //! rad), so they never serve as sources or targets and the rounds keep the other phases.
  //! False: only the bridge's free states must fit; every step is still checked.
  bool check_end_states = true;
  //! Jacobi passes of x_q <- (x_(q-1) + 2 x_q + x_(q+1)) / 4 over the bridge's free positions
  //! before the check: they remove the sampler's step-to-step jitter and keep the route and the
  //! pinned ends. Velocities are then rewritten as position differences over dt, so every bridge
  //! state is consistent with the integrator (x_t = x_(t-1) + dt v_t). 0 keeps raw samples.
  //! 300 passes smooth over about a dozen steps: with the 19k-step Large stitcher they raise the
  //! share of bridges within the step limit from 16% (10 passes) to 63% (hmd_pte_bench). With the
  //! 60k-step XXLarge stitcher 100 passes keep 16% of the stitches tried, 300 keep 34%, 1000 keep
  //! 60% but pull bridges toward the straight chord between their pinned ends (the passes' fixed
  //! point), and the round covers fewer start-goal pairs (docs/pte.md).
  int smooth_iterations = 300;
  std::string sampler = "ddim";  //!< ddim or ddpm
  int steps = 10;                //!< DDIM steps
  int batch = 256;               //!< stitches per batched denoising call
};

//! One PTE run: R rounds of one strategy, each with the same budget.
struct PteConfig {
  Strategy strategy = Strategy::kLinear;
  int rounds = 5;
  //! Budget per round: kept stitches, or (when transitions > 0) kept transitions.
  int64_t stitches = 2000;
  int64_t transitions = 0;
  //! Stop a round with an error after this many attempts per budgeted stitch.
  int max_attempts_per_stitch = 20;
  uint64_t seed = 0;
  int threads = 2;
  StitchConfig stitch;

  //! Throws std::invalid_argument naming the field and the expected value.
  void validate() const;
};

//! Reads a scene's PTE settings file (config/<scene>-pte.yaml): optional top-level strategy,
//! rounds, stitches, transitions, seed, threads and max_attempts_per_stitch, and an optional
//! `stitch` map of StitchConfig's fields by name; what the file leaves out keeps its default, or
//! with `extends: <file>` (relative to this file's folder) that file's value, so that a scene
//! states only how it differs from its family's settings.
//! The bridge geometry differs per scene family (Maze2D's 80-state bridges against
//! locomotion's 10-state segments), so it lives in these files rather than in one set of
//! defaults. Throws hmd_planner::ModelError naming the file and the field for an unknown,
//! mistyped or invalid field.
PteConfig loadPteConfig(const std::string& path);

//! The settings that must not change when a run resumes (everything but rounds and threads).
void emitConfig(YAML::Emitter& out, const PteConfig& config);

}  // namespace hmd_pte
