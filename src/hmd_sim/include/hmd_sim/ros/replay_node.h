#pragma once

#include <hmd_msgs/Trajectory.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <deque>
#include <memory>
#include <string>

#include "hmd_sim/scene_adapter.h"

namespace hmd_sim {

//! Draws dataset trajectories replayed from a bag (`rosbag play`, topic /dataset/trajectory) for
//! rviz: `replay/scene` (latched: the world's geoms of the trajectories' scene, e.g. Maze2D's
//! walls or the locomotion floor) and `replay/trajectories` (the last ~keep trajectories as
//! SceneAdapter::tracePath draws them, coloured by PTE round). Private parameters: ~keep (20),
//! ~frame_id (world). Trajectories of another scene than the first one, or malformed, are refused
//! with a warning and counted.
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
  ros::Publisher scene_pub_;
  ros::Publisher trajectories_pub_;
  std::string frame_id_;
  int keep_ = 20;
  std::shared_ptr<const SceneAdapter> scene_;
  std::deque<visualization_msgs::Marker> shown_;
  int next_id_ = 0;
  int64_t refused_ = 0;
};

}  // namespace hmd_sim
