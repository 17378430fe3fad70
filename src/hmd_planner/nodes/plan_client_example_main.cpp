// How another node asks planner_node for a plan: one get_plan call, the answer printed.
// rosrun hmd_planner plan_client_example _start:="[1.0, 1.0, 0.0, 0.0]" _goal:="[7.0, 9.0]"
#include <hmd_msgs/GetPlan.h>
#include <ros/ros.h>

#include <vector>

int main(int argc, char** argv) {
  ros::init(argc, argv, "plan_client_example");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  std::vector<double> start{1.0, 1.0, 0.0, 0.0};
  std::vector<double> goal{7.0, 9.0};
  pnh.param("start", start, start);
  pnh.param("goal", goal, goal);

  ros::ServiceClient client = nh.serviceClient<hmd_msgs::GetPlan>("get_plan");
  if (!client.waitForExistence(ros::Duration(30.0))) {
    ROS_ERROR("plan_client_example: no get_plan service after 30 s (is planner_node running?)");
    return 1;
  }
  hmd_msgs::GetPlan call;
  call.request.start.assign(start.begin(), start.end());
  call.request.goal.assign(goal.begin(), goal.end());
  call.request.level = 0;  // let Adaptive Plan Pondering choose
  call.request.seed = 0;
  if (!client.call(call)) {
    ROS_ERROR("plan_client_example: the get_plan call itself failed (service gone?)");
    return 1;
  }
  if (!call.response.success) {
    ROS_ERROR_STREAM("plan_client_example: refused: " << call.response.message);
    return 1;
  }
  const hmd_msgs::Plan& plan = call.response.plan;
  ROS_INFO_STREAM("plan_client_example: " << call.response.message);
  for (const auto& level : plan.levels) {
    ROS_INFO_STREAM("  level " << level.level << ": stride " << level.stride << ", " << level.length
                               << " states");
  }
  ROS_INFO_STREAM("  dense plan: " << plan.dense_length << " states, planned in "
                                   << plan.planning_time << " s");
  return 0;
}
