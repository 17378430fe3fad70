#pragma once

#include "hmd_sim/scene_adapter.h"
#include "hmd_sim/scene_spec.h"

namespace hmd_sim {

//! Maze2D behind the scene adapter: goals inpainted, wall clearance as plan feasibility, D4RL's
//! fixed-goal (single) and random-goal (multi) evaluation episodes.
class Maze2dAdapter : public SceneAdapter {
 public:
  explicit Maze2dAdapter(SceneSpec spec) : spec_(std::move(spec)) {}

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
  bool goalReached(const Eigen::VectorXd& observation, const Eigen::VectorXd& goal) const override;

  const SceneSpec& spec() const { return spec_; }

 private:
  SceneSpec spec_;
};

}  // namespace hmd_sim
