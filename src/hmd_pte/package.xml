<?xml version="1.0"?>
<package format="2">
  <name>hmd_pte</name>
  <version>0.1.0</version>
  <description>Progressive Trajectory Extension of hmd_ros: a diffusion stitcher that grows long trajectories out of short ones, Linear and Exponential rounds into rosbags, statistics and plots, a CLI and a ROS node.</description>
  <maintainer email="developers@hmd-ros.org">hmd_ros developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>hmd_msgs</depend>
  <depend>hmd_sim</depend>
  <depend>hmd_planner</depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <test_depend>rostest</test_depend>
</package>
