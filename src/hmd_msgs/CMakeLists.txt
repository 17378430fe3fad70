cmake_minimum_required(VERSION 3.16)
project(hmd_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs actionlib_msgs)

add_message_files(FILES Trajectory.msg TrajectoryV1.msg Observation.msg Action.msg PlanLevel.msg Plan.msg PteProgress.msg)
add_service_files(FILES GetPlan.srv Reset.srv SetState.srv GetInfo.srv)
add_action_files(FILES GoToGoal.action RunEpisode.action)
generate_messages(DEPENDENCIES std_msgs actionlib_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs actionlib_msgs)
