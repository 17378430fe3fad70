#include <ros/ros.h>

#include "hmd_planner/ros/controller_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "controller_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  hmd_planner::ControllerNode node(nh, pnh);
  if (!node.init()) return 1;
  // Observations must keep arriving while the action server's thread runs an episode.
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
