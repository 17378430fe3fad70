#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hmd_sim/normalized_score.h"
#include "hmd_sim/scene_shapes.h"

namespace hmd_sim {

//! Box bounds of a vector quantity; an unbounded entry is +-infinity.
struct Bounds {
  Eigen::VectorXd low;
  Eigen::VectorXd high;
};

//! Named per-step values beside the reward (Kitchen: per-subtask completion). Empty for scenes
//! that report nothing.
using EnvInfo = std::map<std::string, double>;

//! How an episode starts. Unset start or goal: the scene's random start and default goal.
struct ResetRequest {
  uint64_t seed = 0;
  std::optional<Eigen::VectorXd> start;
  std::optional<Eigen::VectorXd> goal;
  //! False: the episode never truncates (a continuous data-collection stream, a goal that runs
  //! longer than one evaluation episode). The scene's own termination still applies.
  bool time_limit = true;
};

//! What one step did. `terminated` and `truncated` are exclusive and follow gym's meaning:
//! terminated is the task's own end (Hopper fell); truncated is the time limit
//! (episodeSteps() steps, D4RL's "timeouts"). done() is either of them.
struct StepResult {
  Eigen::VectorXd observation;
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
  EnvInfo info;
  bool done() const { return terminated || truncated; }
};

//! Thrown by step() once the episode has ended; reset() (or setState() to a live state) first.
class EpisodeEndedError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

//! The interface every scene implements (Maze2D, Hopper, Walker2d, Kitchen).
//!
//! The base class owns the episode bookkeeping that every scene shares (step counting, the time
//! limit, termination, the refusal to step an ended episode); a scene implements the physics.
//! Bad arguments throw std::invalid_argument naming the field and what was expected, and leave
//! the environment unchanged.
class Env {
 public:
  virtual ~Env() = default;

  virtual const std::string& name() const = 0;
  virtual int obsDim() const = 0;
  virtual int actionDim() const = 0;
  virtual int stateDim() const = 0;  //!< size of state() / setState()
  //! Control period in seconds: the simulated time one step() advances (physics timestep x
  //! frame skip; Maze2D 0.01, Hopper and Walker2d 0.002 x 4 = 0.008).
  virtual double dt() const = 0;
  virtual int episodeSteps() const = 0;  //!< the time limit of an evaluation episode
  virtual Bounds observationBounds() const = 0;
  virtual Bounds actionBounds() const = 0;
  virtual ReferenceScores referenceScores() const = 0;

  //! Starts an episode: the scene places its start (and goal), the step index returns to 0.
  Eigen::VectorXd reset(const ResetRequest& request);
  //! Applies one action for dt() seconds. Throws std::invalid_argument for a wrong or non-finite
  //! action and EpisodeEndedError once the episode has terminated or truncated; neither changes
  //! the simulation.
  StepResult step(const Eigen::VectorXd& action);

  virtual Eigen::VectorXd observation() const = 0;
  double reward() const { return last_reward_; }  //!< reward of the last step (0 after reset)
  bool terminated() const { return terminated_; }
  bool truncated() const { return truncated_; }
  bool done() const { return terminated_ || truncated_; }
  int stepIndex() const { return step_; }
  //! Whether the current episode truncates after episodeSteps() (ResetRequest::time_limit).
  bool timeLimited() const { return time_limit_; }
  virtual EnvInfo info() const { return {}; }

  //! Whether the scene has a goal to reach (Maze2D); locomotion maximises return instead.
  virtual bool hasGoal() const { return false; }
  //! The current goal; empty when !hasGoal().
  virtual Eigen::VectorXd goal() const { return {}; }
  //! The scene's 2-D occupancy map as text rows, where it has one (Maze2D's layout: '#' wall,
  //! 'O' free, 'G' goal); empty otherwise.
  virtual std::vector<std::string> layoutRows() const { return {}; }
  //! How to draw the goal (Maze2D: the disc the agent must reach); empty without one.
  virtual std::vector<SceneShape> goalShapes() const { return {}; }

  //! The task sets the scene scores an episode on, the default first (Kitchen: partial, mixed,
  //! complete); empty for scenes with a single objective.
  virtual std::vector<std::string> taskSets() const { return {}; }
  //! Chooses the task set the episodes from the next reset() are scored on. Throws
  //! std::invalid_argument naming `task` and listing taskSets() for one the scene does not have
  //! (every name, for scenes without task sets).
  virtual void setTaskSet(const std::string& task);
  //! The task set episodes are scored on; empty for scenes without task sets.
  virtual std::string taskSet() const { return {}; }
  //! The task's progress as text lines for display (Kitchen: each subtask of the task set, done
  //! or not); empty for scenes without such a task.
  virtual std::vector<std::string> statusLines() const { return {}; }

  //! The full simulator state (may hold more than the observation: Hopper's x position and its
  //! unclipped velocities).
  virtual Eigen::VectorXd state() const = 0;
  //! Overwrites the state within the current episode: the step index stays, termination is
  //! judged again on the new state, the time limit is unchanged.
  void setState(const Eigen::VectorXd& state);

 protected:
  //! Places the start (and goal) of a new episode; validates the request before changing
  //! anything.
  virtual void resetScene(const ResetRequest& request) = 0;
  //! Advances the physics by one control period under a validated action; returns the reward.
  virtual double advance(const Eigen::VectorXd& action) = 0;
  //! Validates and writes a full state.
  virtual void writeState(const Eigen::VectorXd& state) = 0;
  //! Whether the current state ends the episode by the task's own rule.
  virtual bool isTerminal() const { return false; }
  //! Why isTerminal() holds, for the refusal message (e.g. "torso height 0.61 <= 0.7").
  virtual std::string terminalReason() const { return "the task ended"; }

 private:
  int step_ = 0;
  bool time_limit_ = true;
  bool terminated_ = false;
  bool truncated_ = false;
  double last_reward_ = 0.0;
};

//! Throws std::invalid_argument unless `value` has `size` finite entries.
void requireFiniteVector(const Eigen::VectorXd& value, int size, const std::string& field);

}  // namespace hmd_sim
