#pragma once

#include <hmd_msgs/Action.h>
#include <hmd_msgs/GetInfo.h>
#include <hmd_msgs/Observation.h>
#include <hmd_msgs/Reset.h>
#include <hmd_msgs/SetState.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "hmd_sim/mujoco_env.h"

namespace hmd_sim {

//! How the simulator advances time.
enum class SimMode {
  kLockstep,  //!< one physics step per received action, as fast as actions arrive
  kRealtime,  //!< a wall-clock timer steps at real_time_factor / dt Hz, holding the last action
};

//! Parses "lockstep" / "realtime"; throws std::invalid_argument otherwise.
SimMode parseSimMode(const std::string& text);

//! ROS wrapper over any scene of the registry (Maze2D, Hopper, Walker2d).
//!
//! Private parameters: ~scene (maze2d-large; any name of knownSceneNames()), ~mode
//! (realtime | lockstep), ~real_time_factor (1.0), ~seed (0, seed of the first reset),
//! ~frame_id (world), ~time_limit (true: episodes truncate after episode_steps),
//! ~tf_skip_bodies ([]: bodies whose tf another publisher, e.g. robot_state_publisher, owns).
//! Subscribes `action`; publishes `observation`, `joint_states`, `scene_markers` (latched
//! MarkerArray of the scene's geoms in their body frames, and its goal), tf frame_id -> every
//! body (but ~tf_skip_bodies, which robot_state_publisher draws from joint_states),
//! `status_markers` (the task's progress as text, for scenes with one: Kitchen), and /clock when
//! /use_sim_time is true; serves `reset`, `set_state`, `get_info`. ~task picks the task set of a
//! scene with several (Kitchen: partial, mixed, complete).
//! Simulation time is kStartOffset + total_steps * dt and never goes back, not even on a reset.
//! Bad actions (and, in lockstep, actions after the episode ended) are refused with a warning
//! and counted; bad requests answer success=false with the library's message. Neither changes
//! the simulation. In realtime mode the timer stops stepping once the episode ended.
class SimNode {
 public:
  //! Simulation time of step 0: ros::Time(0) means "no time yet" under /use_sim_time, and rosbag
  //! refuses messages stamped 0.
  static constexpr double kStartOffset = 1.0;
  //! Height (m) of the status text above the world origin: over the tallest scene (the
  //! kitchen's wall cabinets reach 2.8 m).
  static constexpr double kStatusHeight = 3.1;

  //! Takes the node handle for topics and services and the private one for parameters.
  SimNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

  //! Reads parameters, builds the scene and advertises everything. Returns false (after a
  //! ROS_FATAL that says why) for an unknown scene or an invalid parameter.
  bool init();

 private:
  void onAction(const hmd_msgs::Action::ConstPtr& msg);
  void onTimer(const ros::WallTimerEvent& event);
  bool onReset(hmd_msgs::Reset::Request& req, hmd_msgs::Reset::Response& res);
  bool onSetState(hmd_msgs::SetState::Request& req, hmd_msgs::SetState::Response& res);
  bool onGetInfo(hmd_msgs::GetInfo::Request& req, hmd_msgs::GetInfo::Response& res);

  // The helpers below expect mutex_ to be held.
  void stepLocked(const Eigen::VectorXd& action);
  hmd_msgs::Observation observationLocked(double reward) const;
  //! Publishes the observation, the joint states, every body's transform and (under
  //! /use_sim_time) the clock.
  void publishLocked(const hmd_msgs::Observation& observation);
  void publishSceneMarkersLocked();
  //! Refuses an action: counts it and warns (throttled) with the reason.
  void refuseActionLocked(const std::string& reason);
  ros::Time simTimeLocked() const;

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  SimMode mode_ = SimMode::kRealtime;
  std::string frame_id_;
  bool publish_clock_ = false;

  ros::Subscriber action_sub_;
  ros::Publisher observation_pub_;
  ros::Publisher clock_pub_;
  ros::Publisher joint_state_pub_;
  ros::Publisher scene_markers_pub_;
  ros::Publisher status_markers_pub_;  //!< the task's progress as text (Env::statusLines)
  ros::ServiceServer reset_srv_;
  ros::ServiceServer set_state_srv_;
  ros::ServiceServer get_info_srv_;
  ros::WallTimer timer_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_broadcaster_;

  // Services, the action subscriber and the timer may run on different spinner threads.
  std::mutex mutex_;
  std::unique_ptr<MujocoEnv> env_;
  bool time_limit_ = true;
  std::set<std::string> tf_skip_bodies_;
  std::vector<std::string> joint_names_;
  Eigen::VectorXd held_action_;  //!< realtime mode: the action the timer applies
  uint64_t total_steps_ = 0;
  uint64_t episode_ = 0;
  uint64_t rejected_actions_ = 0;
};

}  // namespace hmd_sim
