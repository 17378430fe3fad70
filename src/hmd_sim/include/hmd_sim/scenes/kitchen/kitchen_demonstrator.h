#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "hmd_sim/scenes/kitchen/kitchen_env.h"
#include "hmd_sim/trajectory_record.h"

namespace hmd_sim {

//! A pose of the end effector (site `end_effector`, between the finger pads) with the finger
//! opening, reached over `duration` seconds and then held for `hold` seconds.
struct HandWaypoint {
  Eigen::Vector3d position;
  Eigen::Quaterniond orientation;
  double fingers = 0.04;  //!< target of each finger joint (0 closed, 0.04 open)
  double duration = 1.0;
  double hold = 0.0;
  //! > 0: after the hold, keep holding (up to kMaxSettleSeconds) until the hand is within this
  //! many metres of the waypoint, for the poses just before a contact.
  double tolerance = 0.0;
};

//! How varied the demonstrations are: every draw comes from the demonstration's seed.
struct KitchenDemoStyle {
  double speed_min = 1.3;  //!< durations are divided by a speed drawn in [min, max]
  double speed_max = 1.8;
  double waypoint_jitter = 0.008;  //!< uniform +- metres on each contact-free waypoint
  double action_noise = 0.05;      //!< Gaussian std added to each action coordinate
};

//! The scripted demonstrator: damped-least-squares inverse kinematics on MuJoCo's site Jacobian
//! drives the end effector through each subtask's waypoint program (approach, grasp or push the
//! handle, move along the joint's arc or slide, release, retreat), computed from the objects'
//! current poses. It acts only through KitchenEnv::step, exactly as a policy would.
class KitchenDemonstrator {
 public:
  //! Longest extra hold of a waypoint with a tolerance.
  static constexpr double kMaxSettleSeconds = 1.5;

  //! The seven subtasks it can do (every subtask of the scene).
  static std::vector<std::string> subtasks();

  KitchenDemonstrator(KitchenEnv& env, KitchenDemoStyle style, uint64_t seed);

  //! Runs the subtasks in order from the environment's current state, stepping until each
  //! program ends (or the episode does); records observations, actions and rewards into
  //! `record` (appending), the full state before each step into record.states. Returns, per
  //! subtask, whether it was satisfied when its program ended.
  std::vector<bool> run(const std::vector<std::string>& sequence, TrajectoryRecord& record);

  //! The action that moves the hand toward `target` this step (arm joints through DLS IK,
  //! fingers toward their target), before noise. Exposed for tests.
  Eigen::VectorXd actionToward(const HandWaypoint& target) const;

  //! The end effector's current world pose.
  Eigen::Vector3d handPosition() const;
  Eigen::Quaterniond handOrientation() const;

 private:
  std::vector<HandWaypoint> program(const std::string& subtask);
  //! Steps the environment through the program; false when the episode ended first.
  bool follow(const std::vector<HandWaypoint>& waypoints, TrajectoryRecord& record);
  Eigen::Vector3d geomPosition(const char* geom) const;
  Eigen::Vector3d jitter();

  KitchenEnv& env_;
  KitchenDemoStyle style_;
  std::mt19937_64 rng_;
  double speed_ = 1.0;
  int site_ = -1;
};

}  // namespace hmd_sim
