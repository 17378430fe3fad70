#include <ros/ros.h>

#include "hmd_planner/ros/planner_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "planner_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  hmd_planner::PlannerNode node(nh, pnh);
  if (!node.init()) return 1;
  // Two threads: one plans while the other keeps accepting requests.
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
