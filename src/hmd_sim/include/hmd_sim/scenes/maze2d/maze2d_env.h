#pragma once

#include "hmd_sim/mujoco_env.h"
#include "hmd_sim/scenes/maze2d/maze2d_spec.h"
#include "hmd_sim/trajectory_record.h"

namespace hmd_sim {

//! Physical constants of D4RL's point mass.
struct Maze2dPhysics {
  static constexpr double kTimestep = 0.01;
  static constexpr double kRadius = 0.1;
  static constexpr double kDensity = 1000.0;
  static constexpr double kDamping = 1.0;
  static constexpr double kGear = 100.0;
  static constexpr double kMaxSpeed = 5.0;  //!< qvel is clipped to this before each step
  static constexpr double kGoalRadius = 0.5;
  static constexpr double kWallHalfHeight = 0.2;
  //! Deepest overlap of sphere and wall the soft contacts allow at full speed (measured: 0.049).
  static constexpr double kMaxContactPenetration = 0.06;
};

//! Whether the agent fits at xy: the cell is on the map and free, and the sphere overlaps a wall
//! no deeper than the soft contacts let it.
bool fitsAt(const MazeLayout& layout, const Eigen::Vector2d& xy);
//! Throws std::invalid_argument naming `field` and the cell unless fitsAt(layout, xy).
void requireFreePosition(const MazeLayout& layout, const Eigen::Vector2d& xy,
                         const std::string& field);

//! Maze2D's sparse reward for every state of a record against `goal`: 1 within kGoalRadius.
void setSparseGoalRewards(TrajectoryRecord& record, const Eigen::Vector2d& goal);
//! Builds the MJCF of a maze: D4RL's point mass and one box per maximal rectangle of wall cells.
std::string buildMaze2dMjcf(const Maze2dSpec& spec);

//! D4RL Maze2D: a point mass (x, y) driven by two motors, obs (x, y, vx, vy), sparse reward
//! ||xy - goal|| <= 0.5. Coordinates follow cellAt()/cellCenter().
class Maze2dEnv : public MujocoEnv {
 public:
  static constexpr int kObsDim = 4;  //!< x, y, vx, vy

  explicit Maze2dEnv(Maze2dSpec spec);
  //! Loads the shipped scene file of that name.
  explicit Maze2dEnv(const std::string& scene);

  const std::string& name() const override { return spec_.name; }
  int obsDim() const override { return kObsDim; }
  int actionDim() const override { return 2; }
  int stateDim() const override { return 4; }
  int episodeSteps() const override { return spec_.episode_steps; }
  Bounds observationBounds() const override;
  Bounds actionBounds() const override;
  ReferenceScores referenceScores() const override { return spec_.reference; }

  Eigen::VectorXd observation() const override;
  bool hasGoal() const override { return true; }
  Eigen::VectorXd goal() const override { return goal_; }
  std::vector<std::string> layoutRows() const override { return spec_.layout.text(); }
  //! A green disc of the goal radius on the floor.
  std::vector<SceneShape> goalShapes() const override;
  //! The sparse reward of the current state: 1 within kGoalRadius of the goal. (reward() is the
  //! last step's, which is the same number after a step.)
  double goalReward() const;

  Eigen::VectorXd state() const override { return observation(); }

  const Maze2dSpec& spec() const { return spec_; }
  const MazeLayout& layout() const { return spec_.layout; }

  void requireFreePosition(const Eigen::Vector2d& xy, const std::string& field) const {
    hmd_sim::requireFreePosition(spec_.layout, xy, field);
  }

 protected:
  //! Start: empty (random free cell + U(+-0.1), velocity N(0, 0.1^2)), (x, y) or (x, y, vx, vy).
  //! Goal: empty (the layout's 'G' cell centre) or (x, y). Both must lie in free space.
  //! Maze2D never terminates: an episode ends at its time limit.
  void resetScene(const ResetRequest& request) override;
  double advance(const Eigen::VectorXd& action) override;
  void writeState(const Eigen::VectorXd& state) override;

 private:
  Maze2dSpec spec_;
  Eigen::VectorXd goal_;
};

}  // namespace hmd_sim
