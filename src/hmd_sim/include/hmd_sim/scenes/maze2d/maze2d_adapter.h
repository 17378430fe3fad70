#pragma once

#include "hmd_sim/scene_adapter.h"
#include "hmd_sim/scenes/maze2d/maze2d_spec.h"

namespace hmd_sim {

//! Maze2D behind the scene adapter: goals inpainted, wall clearance as plan feasibility, D4RL's
//! fixed-goal (single) and random-goal (multi) evaluation episodes.
class Maze2dAdapter : public SceneAdapter {
 public:
  explicit Maze2dAdapter(Maze2dSpec spec) : spec_(std::move(spec)) {}

  const std::string& scene() const override { return spec_.name; }
  std::string family() const override { return "maze2d"; }
  std::unique_ptr<MujocoEnv> makeEnv() const override;
  ReferenceScores referenceScores() const override { return spec_.reference; }
  int episodeSteps() const override { return spec_.episode_steps; }
  bool hasGoal() const override { return true; }

  std::vector<std::string> evaluationTasks() const override { return {"single", "multi"}; }
  //! single: the seeded random start and the layout's 'G' cell; multi: the same start and a
  //! seeded random free cell other than the start's.
  EpisodeSetup evaluationEpisode(const std::string& task, uint64_t seed) const override;

  void requireValidStart(const Eigen::VectorXd& observation,
                         const std::string& field) const override;
  void requireValidGoal(const Eigen::VectorXd& goal, const std::string& field) const override;
  //! Share of consecutive dense states whose segment (checked at 3 points) keeps the agent's
  //! clearance from every wall.
  double planFeasibility(const Eigen::MatrixXd& dense) const override;
  double planCost(const Eigen::MatrixXd& dense) const override;
  bool stateFits(const Eigen::VectorXd& observation) const override;
  Bounds stateBox() const override;
  bool goalReached(const Eigen::VectorXd& observation, const Eigen::VectorXd& goal) const override;

  double controlPeriod() const override;
  //! 1.5 x the largest move of one step (sqrt(2) x the speed clip x dt): consecutive pieces of
  //! one collection stream, and nothing else, lie this close.
  double continuationGap() const override;
  std::vector<int> reachDims() const override { return {0, 1}; }
  std::vector<std::pair<int, int>> velocityOfPosition() const override { return {{0, 2}, {1, 3}}; }
  //! The sparse goal reward against record.goal (x, y); throws std::invalid_argument for a record
  //! without a 2-D goal.
  bool labelRewardsFromStates(TrajectoryRecord& record) const override;
  std::unique_ptr<DatasetCoverage> makeDatasetCoverage() const override;
  std::string describeDataset(const std::vector<TrajectoryRecord>& records) const override;
  void plotDataset(const std::vector<TrajectoryRecord>& records, const DatasetPicture& picture,
                   const std::string& path) const override;
  void plotEpisode(const EpisodePicture& picture, const std::string& path) const override;
  std::vector<Eigen::Vector3d> tracePath(const TrajectoryRecord& record) const override;
  std::vector<Eigen::Vector3d> planPoints(const Eigen::MatrixXd& states, int stride,
                                          const Eigen::Vector3d& origin) const override;
  std::string planAnchorBody() const override { return ""; }
  //! The waypoint expert's continuous streams (CollectKind::kStandard).
  std::vector<TrajectoryRecord> collectDemonstrations(int64_t transitions, uint64_t seed,
                                                      int threads) const override;

  const Maze2dSpec& spec() const { return spec_; }

 private:
  Maze2dSpec spec_;
};

}  // namespace hmd_sim
