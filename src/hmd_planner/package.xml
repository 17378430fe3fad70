<?xml version="1.0"?>
<package format="2">
  <name>hmd_planner</name>
  <version>0.1.0</version>
  <description>Diffusion core (temporal U-Net, Gaussian diffusion with inpainting, DDPM/DDIM, heads, trainer) and the HM-Diffuser, HD and Diffuser planners of hmd_ros.</description>
  <maintainer email="developers@hmd-ros.org">hmd_ros developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>hmd_msgs</depend>
  <depend>hmd_sim</depend>
  <depend>roscpp</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>yaml-cpp</depend>
  <test_depend>rostest</test_depend>
</package>
