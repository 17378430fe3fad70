#pragma once

#include <hmd_msgs/Trajectory.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <deque>
#include <string>

#include "hmd_sim/maze_layout.h"

namespace hmd_sim {

//! Draws dataset trajectories replayed from a bag (`rosbag play`, topic /dataset/trajectory) for
//! rviz: `replay/maze` (latched walls of the trajectories' scene) and `replay/trajectories` (the
//! last ~keep trajectories, coloured by PTE round). Private parameters: ~keep (20), ~frame_id
//! (world). Trajectories of another scene than the first one, or malformed, are refused with a
//! warning and counted.
class ReplayNode {
 public:
  ReplayNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  bool init();
  int64_t refused() const { return refused_; }

 private:
  void onTrajectory(const hmd_msgs::Trajectory::ConstPtr& message);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  ros::Subscriber trajectory_sub_;
  ros::Publisher maze_pub_;
  ros::Publisher trajectories_pub_;
  std::string frame_id_;
  int keep_ = 20;
  std::string scene_;
  std::deque<visualization_msgs::Marker> shown_;
  int next_id_ = 0;
  int64_t refused_ = 0;
};

}  // namespace hmd_sim
