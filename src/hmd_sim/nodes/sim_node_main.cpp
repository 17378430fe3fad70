#include <ros/ros.h>

#include "hmd_sim/ros/sim_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  hmd_sim::SimNode node(nh, pnh);
  if (!node.init()) return 1;
  // Two threads, so that a service call is answered while actions are being stepped.
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
