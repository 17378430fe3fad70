#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "hmd_sim/scene_adapter.h"
#include "hmd_sim/scenes/kitchen/kitchen_spec.h"

namespace hmd_sim {

//! Franka Kitchen behind the scene adapter: plans maximise the return of a task set (no goal to
//! inpaint: the task set, an evaluation task, fixes the goal part of the observation); plan
//! feasibility from the joint ranges of the robot and the articulated objects; rewards a
//! function of the observation, so PTE labels stitched data exactly.
class KitchenEnv;

class KitchenAdapter : public SceneAdapter {
 public:
  explicit KitchenAdapter(KitchenSpec spec);
  ~KitchenAdapter() override;

  const std::string& scene() const override { return spec_.name; }
  std::string family() const override { return "kitchen"; }
  std::unique_ptr<MujocoEnv> makeEnv() const override;
  ReferenceScores referenceScores() const override { return spec_.reference; }
  int episodeSteps() const override { return spec_.episode_steps; }
  bool hasGoal() const override { return false; }

  //! The task sets: partial, mixed, complete.
  std::vector<std::string> evaluationTasks() const override { return spec_.taskSetNames(); }
  //! The start pose with the task set's goal and the seed's observation noise.
  EpisodeSetup evaluationEpisode(const std::string& task, uint64_t seed) const override;

  void requireValidStart(const Eigen::VectorXd& observation,
                         const std::string& field) const override;
  //! Always throws: the task set fixes the goal.
  void requireValidGoal(const Eigen::VectorXd& goal, const std::string& field) const override;
  //! Share of dense states whose joint coordinates (robot, knobs, switch, doors) lie within their
  //! ranges, widened by kJointTolerance for the observation noise and soft limits.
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
  //! The 30 simulator coordinates (the goal part is constant within a dataset).
  std::vector<int> reachDims() const override;
  std::vector<std::pair<int, int>> velocityOfPosition() const override { return {}; }
  //! The number of the task set's subtasks satisfied after each step (labelKitchenRewards).
  bool labelRewardsFromStates(TrajectoryRecord& record) const override;
  std::unique_ptr<DatasetCoverage> makeDatasetCoverage() const override { return nullptr; }
  //! Lengths and returns, and per subtask the share of trajectories that end with it done.
  std::string describeDataset(const std::vector<TrajectoryRecord>& records) const override;
  void plotDataset(const std::vector<TrajectoryRecord>& records, const DatasetPicture& picture,
                   const std::string& path) const override;
  //! Per subtask of the scene: its distance to its goal over the steps, executed (solid) and
  //! planned (markers).
  void plotEpisode(const EpisodePicture& picture, const std::string& path) const override;
  //! The end effector's path, from the recorded full states.
  std::vector<Eigen::Vector3d> tracePath(const TrajectoryRecord& record) const override;
  //! The end effector where the planned robot and object positions (the observation's first 30
  //! values, the scene's qpos) put it.
  std::vector<Eigen::Vector3d> planPoints(const Eigen::MatrixXd& states, int stride,
                                          const Eigen::Vector3d& origin) const override;
  std::string planAnchorBody() const override { return ""; }
  //! The scripted demonstrator's pool (collectKitchenPool) labelled as the partial dataset.
  std::vector<TrajectoryRecord> collectDemonstrations(int64_t transitions, uint64_t seed,
                                                      int threads) const override;

  static constexpr double kJointTolerance = 0.05;

 private:
  //! The end effector at `rows` simulator states, `fill(t, state)` writing the t-th. One env,
  //! made on first use, serves every call (compiling the MJCF for each plan drawn would cost
  //! more than drawing it); concurrent callers take turns.
  std::vector<Eigen::Vector3d> handPositions(
      Eigen::Index rows, const std::function<void(Eigen::Index, Eigen::VectorXd&)>& fill) const;

  KitchenSpec spec_;
  int nq_ = 0;  //!< qpos width: the observation's and the state's first nq_ values
  int obs_dim_ = 0;
  int state_dim_ = 0;
  mutable std::mutex hand_mutex_;
  mutable std::unique_ptr<KitchenEnv> hand_env_;
  //! (observation index, low, high) of every limited hinge or slide coordinate.
  std::vector<std::pair<int, std::pair<double, double>>> limits_;
  double control_period_ = 0.0;
};

}  // namespace hmd_sim
