#pragma once

#include <utility>
#include <vector>

#include "hmd_sim/scene_adapter.h"
#include "hmd_sim/scenes/locomotion/locomotion_env.h"

namespace hmd_sim {

//! Hopper and Walker2d behind the scene adapter: no goal (plans maximise return), evaluation
//! episodes from the seeded noisy initial pose, plan feasibility from joint limits and the
//! observation's velocity clip.
class LocomotionAdapter : public SceneAdapter {
 public:
  explicit LocomotionAdapter(LocomotionSpec spec);

  const std::string& scene() const override { return spec_.name; }
  std::string family() const override { return "locomotion"; }
  std::unique_ptr<MujocoEnv> makeEnv() const override;
  ReferenceScores referenceScores() const override { return spec_.reference; }
  int episodeSteps() const override { return spec_.episode_steps; }
  bool hasGoal() const override { return false; }

  std::vector<std::string> evaluationTasks() const override { return {"return"}; }
  EpisodeSetup evaluationEpisode(const std::string& task, uint64_t seed) const override;

  //! Every finite observation is a valid start.
  void requireValidStart(const Eigen::VectorXd& observation,
                         const std::string& field) const override;
  //! Always throws: these scenes have no goal.
  void requireValidGoal(const Eigen::VectorXd& goal, const std::string& field) const override;
  //! Share of dense states whose joint angles lie within their ranges (plus the soft limits'
  //! kJointTolerance) and whose velocities lie within the clip.
  double planFeasibility(const Eigen::MatrixXd& dense) const override;
  double planCost(const Eigen::MatrixXd& /*dense*/) const override { return 0.0; }
  bool stateFits(const Eigen::VectorXd& observation) const override;
  Bounds stateBox() const override;
  bool goalReached(const Eigen::VectorXd& /*observation*/,
                   const Eigen::VectorXd& /*goal*/) const override {
    return false;
  }

  double controlPeriod() const override { return control_period_; }
  double continuationGap() const override { return 0.0; }
  //! The whole observation: which part of a pose makes a bridge land on a target is what the
  //! segment PTE (the locomotion planning issue) measures.
  std::vector<int> reachDims() const override;
  std::vector<std::pair<int, int>> velocityOfPosition() const override { return {}; }
  //! Always false: the dense reward needs the x velocity the observation leaves out, so a
  //! learned reward head labels stitched states.
  bool labelRewardsFromStates(TrajectoryRecord& /*record*/) const override { return false; }
  std::unique_ptr<DatasetCoverage> makeDatasetCoverage() const override { return nullptr; }
  std::string describeDataset(const std::vector<TrajectoryRecord>& records) const override;
  void plotDataset(const std::vector<TrajectoryRecord>& records, const DatasetPicture& picture,
                   const std::string& path) const override;
  //! The executed (solid) and first planned (markers) observations over time, the torso's
  //! height and angle and the first joints.
  void plotEpisode(const EpisodePicture& picture, const std::string& path) const override;
  //! Needs the full states (qpos[0] = x, qpos[1] = height) that make collect records.
  std::vector<Eigen::Vector3d> tracePath(const TrajectoryRecord& record) const override;
  //! The observation leaves out x: each state's x is the previous one's plus its planned x
  //! velocity times stride control periods, from origin's x.
  std::vector<Eigen::Vector3d> planPoints(const Eigen::MatrixXd& states, int stride,
                                          const Eigen::Vector3d& origin) const override;
  std::string planAnchorBody() const override { return "torso"; }
  //! Always throws: locomotion datasets come from SAC policies (make collect,
  //! hmd_collect_policy).
  std::vector<TrajectoryRecord> collectDemonstrations(int64_t transitions, uint64_t seed,
                                                      int threads) const override;

  //! MuJoCo's joint limits are soft: recorded states pass them by a few hundredths of a radian.
  static constexpr double kJointTolerance = 0.05;

 private:
  LocomotionSpec spec_;
  //! (observation index, low, high) of every limited joint angle.
  std::vector<std::pair<int, std::pair<double, double>>> limits_;
  int velocity_begin_ = 0;
  int obs_dim_ = 0;
  double control_period_ = 0.0;
};

}  // namespace hmd_sim
