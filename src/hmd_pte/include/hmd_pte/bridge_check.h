#pragma once

#include <memory>
#include <vector>

#include "hmd_sim/scene_adapter.h"
#include "hmd_sim/trajectory_record.h"

namespace hmd_pte {

//! Why a sampled bridge is refused.
enum class BridgeVerdict {
  kValid,
  //! a state the scene does not accept (SceneAdapter::stateFits; Maze2D: in a wall; locomotion:
  //! a joint beyond its limit or a velocity beyond the clip) or one that is not finite
  kWall,
  kStep  //!< a step longer than the dynamics allow
};

//! What a stitched trajectory must satisfy: every state fits the scene
//! (SceneAdapter::stateFits) and no two consecutive states lie further apart than max_step in
//! the scene's reach dimensions (Maze2D: x, y), the largest move the dynamics allow per step.
class BridgeCheck {
 public:
  //! `scale` multiplies each reach dimension before distances are taken (empty: 1; see
  //! TargetIndex). Throws std::invalid_argument for a non-positive max_step, a scene without
  //! reach dims, or a scale of another length or not positive and finite.
  BridgeCheck(std::shared_ptr<const hmd_sim::SceneAdapter> scene, double max_step,
              std::vector<double> scale = {});
  //! States rows [first, last) of a rows x obs_dim array; steps are checked between consecutive
  //! rows of that range.
  BridgeVerdict check(const float* states, int obs_dim, int first, int last) const;
  //! The same for a bridge between two states of the data, rows first and last - 1: every step
  //! is checked, but only the free rows between them must fit the scene, the ends being states
  //! the data shows (PteConfig's stitch.check_end_states = false).
  BridgeVerdict checkBetweenDataStates(const float* states, int obs_dim, int first, int last) const;
  BridgeVerdict check(const hmd_sim::TrajectoryRecord& record) const {
    return check(record.observations.data(), record.obs_dim, 0, record.length());
  }
  double maxStep() const { return max_step_; }
  //! Largest change in `reach_dims` (each times its `scale`, empty: 1) between consecutive
  //! states in the records.
  static double largestStep(const std::vector<hmd_sim::TrajectoryRecord>& records,
                            const std::vector<int>& reach_dims,
                            const std::vector<double>& scale = {});

 private:
  //! Steps between consecutive rows of [first, last); fitting for rows of [fit_first, fit_last).
  BridgeVerdict checkRows(const float* states, int obs_dim, int first, int last, int fit_first,
                          int fit_last) const;

  std::shared_ptr<const hmd_sim::SceneAdapter> scene_;
  std::vector<int> reach_dims_;
  std::vector<double> scale_;
  double max_step_;
};

//! The Euclidean distance over `dims` with each dimension times its `scale`; with an empty
//! scale exactly hmd_sim::reachDistance (Maze2D's joins, indices and checks).
float scaledReachDistance(const float* a, const float* b, const std::vector<int>& dims,
                          const std::vector<double>& scale);

//! Sets rows 1 .. rows - 2 of a rows x obs_dim array to row 0's value in every column where row 0
//! and row rows - 1 hold exactly the same value. A bridge's two ends are data states, and data
//! states that agree exactly in a column do so because the column does not move (Kitchen's goal,
//! an object no demonstration touches when the observation has no noise): the sampled interior
//! would otherwise carry the stitcher's small errors there, which the planners' normalisers then
//! blow up to unit variance in a column that is constant everywhere else.
void holdAgreeingColumns(float* states, int obs_dim, int rows);

//! Clamps rows [first, last) of a rows x obs_dim array to [low[d], high[d]] in each column d
//! (infinite bounds leave a column as it is; a NaN stays NaN, which BridgeCheck refuses).
//! Throws std::invalid_argument unless low and high have obs_dim entries with low <= high.
void clampToBounds(float* states, int obs_dim, int first, int last, const std::vector<float>& low,
                   const std::vector<float>& high);

//! 1 / the standard deviation of each of `dims` over every state of the records (a constant
//! dimension gets 1): the scale of a normalised full-state distance. Throws
//! std::invalid_argument for records without states.
std::vector<double> spreadScale(const std::vector<hmd_sim::TrajectoryRecord>& records,
                                const std::vector<int>& dims);

}  // namespace hmd_pte
