#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hmd_sim/dataset_coverage.h"
#include "hmd_sim/mujoco_env.h"
#include "hmd_sim/trajectory_record.h"

namespace hmd_sim {

//! Where an evaluation episode starts and what it aims at.
struct EpisodeSetup {
  Eigen::VectorXd start;  //!< the full observation the episode starts from
  Eigen::VectorXd goal;   //!< the goal position (Maze2D: x, y); empty for return objectives
};

//! What an episode picture shows: the plan's levels (coarse to fine) and the states visited.
struct EpisodePicture {
  struct Level {
    int level = 0;           //!< 1 = dense
    Eigen::MatrixXd states;  //!< one observation per row
  };
  std::vector<Level> plan;
  Eigen::MatrixXd executed;  //!< one observation per row, the start first
  Eigen::VectorXd goal;      //!< empty without a goal
  std::string title;
};

//! What a dataset picture shows.
struct DatasetPicture {
  std::string title;
  int sample = 30;  //!< trajectories drawn, a seeded random choice
  uint64_t seed = 0;
  //! Instead of a sample: the scene shaded by what the set covers and its longest trajectories
  //! (PTE's per-round maps); scenes without coverage draw their usual picture.
  bool coverage_map = false;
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
  //! The box of observations stateFits accepts, per dimension and without its tolerances: where
  //! PTE may project a sampled bridge state, as MuJoCo's limit constraints hold a joint at its
  //! range's end and the env clips its velocities (locomotion: joint angles within their ranges,
  //! velocities within the clip; Kitchen: the joints' ranges; Maze2D: unbounded, its walls are no
  //! box). An unbounded dimension is +-infinity.
  virtual Bounds stateBox() const = 0;
  //! Whether an observation has reached a goal (Maze2D: within 0.5 of it); false without goals.
  virtual bool goalReached(const Eigen::VectorXd& observation,
                           const Eigen::VectorXd& goal) const = 0;

  // Data: training, PTE and dataset reports.

  //! The control period in seconds (Env::dt(): timestep x frame skip).
  virtual double controlPeriod() const = 0;
  //! Largest distance between one trajectory's last observation and the next one's first for
  //! training to treat them as one continuous stream (Maze2D's collection streams are cut at goal
  //! arrivals); 0: trajectories are never joined (episodes end by termination or time limit).
  virtual double continuationGap() const = 0;
  //! Observation dimensions in which PTE measures reachability (a bridge passing near a target's
  //! head) and step sizes (Maze2D: x, y).
  virtual std::vector<int> reachDims() const = 0;
  //! (position dim, velocity dim) pairs whose velocity a smoothed bridge rewrites as position
  //! differences over the control period (Maze2D: (0, 2), (1, 3)); empty: none.
  virtual std::vector<std::pair<int, int>> velocityOfPosition() const = 0;
  //! Sets record.rewards from its observations and goal where the scene's reward is a function of
  //! them (Maze2D: the sparse goal reward) and returns true; returns false, changing nothing,
  //! where rewards need a learned reward head (locomotion).
  virtual bool labelRewardsFromStates(TrajectoryRecord& record) const = 0;
  //! A fresh (empty) coverage union for this scene; nullptr for scenes without coverage.
  virtual std::unique_ptr<DatasetCoverage> makeDatasetCoverage() const = 0;
  //! A report of a dataset of this scene, in its terms (Maze2D: lengths and start-goal coverage;
  //! locomotion: returns, normalized scores and lengths).
  virtual std::string describeDataset(const std::vector<TrajectoryRecord>& records) const = 0;
  //! Writes a PNG of a dataset (Maze2D: trajectories on the map; locomotion: the distribution
  //! of returns). Throws std::runtime_error naming the path when it cannot be written.
  virtual void plotDataset(const std::vector<TrajectoryRecord>& records,
                           const DatasetPicture& picture, const std::string& path) const = 0;
  //! Writes a PNG of one planned and executed episode (Maze2D: plan levels and path on the map;
  //! locomotion: the executed and planned observations over time).
  virtual void plotEpisode(const EpisodePicture& picture, const std::string& path) const = 0;
  //! Where a trajectory went, one point per step in the world frame, for rviz (Maze2D: x, y just
  //! above the floor; locomotion: the torso's x and height from the recorded full states).
  //! Throws std::invalid_argument naming the trajectory when it cannot be traced.
  virtual std::vector<Eigen::Vector3d> tracePath(const TrajectoryRecord& record) const = 0;
  //! Where a plan's observations [N, obs_dim] put the robot, one point per state, for rviz; the
  //! states are `stride` control periods apart. `origin` is the world position of the body
  //! planAnchorBody() names at the plan's first state, for what the observation leaves out
  //! (Maze2D: x, y just above the floor, origin unused; locomotion: the torso's x dead-reckoned
  //! from origin by the planned x velocity, and its planned height; Kitchen: the end effector
  //! from the planned joint positions, origin unused). Throws std::invalid_argument naming the
  //! expected width when the states are not the scene's observations.
  virtual std::vector<Eigen::Vector3d> planPoints(const Eigen::MatrixXd& states, int stride,
                                                  const Eigen::Vector3d& origin) const = 0;
  //! The simulator body (its tf frame) whose position is planPoints' origin; "" when the
  //! observation holds the whole position.
  virtual std::string planAnchorBody() const = 0;
  //! The family's scripted demonstrations of `transitions` steps or more, deterministic for a
  //! seed whatever the thread count (Maze2D: the waypoint expert's continuous streams, as D4RL
  //! collected them). Throws std::invalid_argument where the family's data come from a learned
  //! policy instead (locomotion: make collect, hmd_collect_policy).
  virtual std::vector<TrajectoryRecord> collectDemonstrations(int64_t transitions, uint64_t seed,
                                                              int threads) const = 0;
};

}  // namespace hmd_sim
