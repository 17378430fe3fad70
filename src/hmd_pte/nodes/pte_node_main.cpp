#include <ros/ros.h>

#include "hmd_pte/pte_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "pte_node");
  ros::NodeHandle pnh("~");
  hmd_pte::PteNode node(pnh);
  if (!node.init()) return 1;
  const int code = node.run();
  // Let latched subscribers receive the final report before the node goes away.
  ros::Duration(0.5).sleep();
  return code;
}
