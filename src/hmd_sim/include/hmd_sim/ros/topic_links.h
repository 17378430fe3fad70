#pragma once

#include <ros/ros.h>

#include <functional>

namespace hmd_sim {

//! Waits (wall time, polling every 5 ms) until `linked()` holds; false when `seconds` pass or ROS
//! shuts down first. ROS drops a message published before the subscriber's connection is up, and
//! a node connects to a new publisher on its own schedule, slowly on a loaded machine: a node
//! whose first message must arrive (an action in lockstep) waits for the link with this.
inline bool waitForTopicLinks(const std::function<bool()>& linked, double seconds) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(seconds);
  while (!linked()) {
    if (!ros::ok() || ros::WallTime::now() > deadline) return false;
    ros::WallDuration(0.005).sleep();
  }
  return true;
}

}  // namespace hmd_sim
