#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "hmd_sim/mujoco_env.h"

namespace hmd_sim {

//! Where an evaluation episode starts and what it aims at.
struct EpisodeSetup {
  Eigen::VectorXd start;  //!< the full observation the episode starts from
  Eigen::VectorXd goal;   //!< the goal position (Maze2D: x, y); empty for return objectives
};

//! What the generic layers (planner, evaluation, controller) ask of a scene family, behind one
//! ROS-free, torch-free interface: a family is one folder plus one line in the registry
//! (scene_registry.cpp), and nothing outside it includes its headers.
class SceneAdapter {
 public:
  virtual ~SceneAdapter() = default;

  virtual const std::string& scene() const = 0;
  virtual std::string family() const = 0;
  virtual std::unique_ptr<MujocoEnv> makeEnv() const = 0;
  virtual ReferenceScores referenceScores() const = 0;
  virtual int episodeSteps() const = 0;
  //! Goal scenes plan by inpainting a goal; the others maximise return.
  virtual bool hasGoal() const = 0;

  //! Evaluation tasks this scene runs (Maze2D: single, multi; locomotion: return); the first is
  //! the default.
  virtual std::vector<std::string> evaluationTasks() const = 0;
  //! The seeded start (and goal) of an evaluation episode. Throws std::invalid_argument naming
  //! the task for one the scene does not run.
  virtual EpisodeSetup evaluationEpisode(const std::string& task, uint64_t seed) const = 0;

  //! Throws std::invalid_argument naming `field` unless a plan may start at this observation
  //! (Maze2D: in free space on the map). Dimensions and finiteness are checked by the caller.
  virtual void requireValidStart(const Eigen::VectorXd& observation,
                                 const std::string& field) const = 0;
  //! Throws std::invalid_argument naming `field` unless this is a goal of the scene (Maze2D: a
  //! free position or full observation; scenes without goals refuse every goal).
  virtual void requireValidGoal(const Eigen::VectorXd& goal, const std::string& field) const = 0;

  //! Share of a dense plan's steps the scene accepts: the first criterion for choosing among
  //! candidate plans (Maze2D: segments clear of walls; locomotion: joint angles within their
  //! limits and velocities within the observation's clip).
  virtual double planFeasibility(const Eigen::MatrixXd& dense) const = 0;
  //! Tie-break among equally feasible plans, lower is better (Maze2D: xy path length).
  virtual double planCost(const Eigen::MatrixXd& dense) const = 0;
  //! Whether one observation is a place the agent can be (a route keeper's subgoal).
  virtual bool stateFits(const Eigen::VectorXd& observation) const = 0;
  //! Whether an observation has reached a goal (Maze2D: within 0.5 of it); false without goals.
  virtual bool goalReached(const Eigen::VectorXd& observation,
                           const Eigen::VectorXd& goal) const = 0;
};

}  // namespace hmd_sim
