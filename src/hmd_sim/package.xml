<?xml version="1.0"?>
<package format="2">
  <name>hmd_sim</name>
  <version>0.1.0</version>
  <description>MuJoCo Maze2D simulator for hmd_ros: a ROS-free Env library, expert data collection into rosbags, dataset statistics, and the sim node.</description>
  <maintainer email="developers@hmd-ros.org">hmd_ros developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>hmd_msgs</depend>
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <!-- The kitchen Panda in rviz: robot_state_publisher reads its URDF (models/kitchen). -->
  <exec_depend>robot_state_publisher</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>urdfdom</test_depend>
</package>
