#include <ros/ros.h>

#include "hmd_sim/ros/replay_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "replay_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  hmd_sim::ReplayNode node(nh, pnh);
  if (!node.init()) return 1;
  ros::spin();
  return 0;
}
