cmake_minimum_required(VERSION 3.16)
project(hmd_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  hmd_msgs roscpp rosbag rosgraph_msgs std_msgs geometry_msgs sensor_msgs visualization_msgs tf2_ros)
find_package(Eigen3 REQUIRED)
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Threads REQUIRED)

# Generated message headers (devel/include) for the ROS-facing targets.
include_directories(include ${catkin_INCLUDE_DIRS})

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES hmd_sim hmd_sim_dataset
  CATKIN_DEPENDS hmd_msgs roscpp rosbag
  DEPENDS EIGEN3)

# ROS-free core: scenes, MuJoCo env, expert, collection, statistics and plots.
add_library(hmd_sim
  src/mujoco_model.cpp
  src/yaml_fields.cpp
  src/env.cpp
  src/mujoco_env.cpp
  src/scene_registry.cpp
  src/trajectory_record.cpp
  src/dataset_stats.cpp
  src/episode_segments.cpp
  src/return_stats.cpp
  src/line_chart.cpp
  src/progress.cpp
  src/cli_args.cpp
  src/text_file.cpp
  src/worker_pool.cpp
  # Scene families: one folder each, listed only by scene_registry.cpp.
  src/scenes/maze2d/maze_layout.cpp
  src/scenes/maze2d/maze2d_spec.cpp
  src/scenes/maze2d/maze2d_env.cpp
  src/scenes/maze2d/waypoint_controller.cpp
  src/scenes/maze2d/collector.cpp
  src/scenes/maze2d/cell_coverage.cpp
  src/scenes/maze2d/maze_plot.cpp
  src/scenes/maze2d/reference_scores.cpp
  src/scenes/maze2d/maze2d_adapter.cpp
  src/scenes/locomotion/locomotion_env.cpp
  src/scenes/locomotion/locomotion_adapter.cpp
  src/scenes/kitchen/kitchen_spec.cpp
  src/scenes/kitchen/kitchen_env.cpp
  src/scenes/kitchen/kitchen_demonstrator.cpp
  src/scenes/kitchen/kitchen_dataset.cpp
  src/scenes/kitchen/kitchen_adapter.cpp)
target_include_directories(hmd_sim PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_compile_definitions(hmd_sim PRIVATE
  HMD_SIM_SCENE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models/maze2d"
  HMD_SIM_LOCOMOTION_SCENE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models/locomotion"
  HMD_SIM_KITCHEN_SCENE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models/kitchen")
target_link_libraries(hmd_sim PUBLIC mujoco::mujoco yaml-cpp ${OpenCV_LIBS} Threads::Threads)

# Datasets as rosbags of hmd_msgs/Trajectory (needs rosbag, not a running ROS master).
add_library(hmd_sim_dataset src/dataset_bag.cpp)
target_include_directories(hmd_sim_dataset PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(hmd_sim_dataset PUBLIC hmd_sim ${catkin_LIBRARIES})
add_dependencies(hmd_sim_dataset ${catkin_EXPORTED_TARGETS})

add_executable(hmd_dataset_stats tools/hmd_dataset_stats.cpp)
target_link_libraries(hmd_dataset_stats hmd_sim_dataset)
foreach(tool hmd_collect hmd_reference_scores)
  add_executable(${tool} tools/scenes/maze2d/${tool}.cpp)
  target_link_libraries(${tool} hmd_sim_dataset)
endforeach()
foreach(tool hmd_collect_kitchen hmd_kitchen_demos)
  add_executable(${tool} tools/scenes/kitchen/${tool}.cpp)
  target_link_libraries(${tool} hmd_sim_dataset)
endforeach()

# Screenshots of an X display (rviz under Xvfb for `make rviz-snapshot`).
find_package(X11 REQUIRED)
add_executable(hmd_screenshot tools/hmd_screenshot.cpp)
target_include_directories(hmd_screenshot PRIVATE ${X11_INCLUDE_DIR})
target_link_libraries(hmd_screenshot hmd_sim ${X11_LIBRARIES})

add_library(hmd_sim_ros
  src/ros/sim_node.cpp src/ros/shape_markers.cpp src/ros/path_markers.cpp src/ros/replay_node.cpp)
target_link_libraries(hmd_sim_ros PUBLIC hmd_sim_dataset ${catkin_LIBRARIES})
add_dependencies(hmd_sim_ros ${catkin_EXPORTED_TARGETS})
add_executable(sim_node nodes/sim_node_main.cpp)
target_link_libraries(sim_node hmd_sim_ros)
add_executable(action_driver nodes/action_driver_main.cpp)
target_link_libraries(action_driver ${catkin_LIBRARIES})
add_dependencies(action_driver ${catkin_EXPORTED_TARGETS})
add_executable(replay_node nodes/replay_node_main.cpp)
target_link_libraries(replay_node hmd_sim_ros)
add_executable(sim_loop_bench nodes/sim_loop_bench.cpp)
target_link_libraries(sim_loop_bench ${catkin_LIBRARIES})
add_dependencies(sim_loop_bench ${catkin_EXPORTED_TARGETS})

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(hmd_sim_bench bench/scenes/env_step_bench.cpp)
  target_link_libraries(hmd_sim_bench hmd_sim benchmark::benchmark)
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_hmd_sim
    test/test_scene_adapters.cpp
    test/scenes/maze2d/test_maze_layout.cpp
    test/scenes/maze2d/test_maze2d_env.cpp
    test/scenes/maze2d/test_collector.cpp
    test/scenes/maze2d/test_cell_coverage.cpp
    test/scenes/locomotion/test_locomotion_env.cpp
    test/scenes/kitchen/test_kitchen_env.cpp
    test/scenes/kitchen/test_kitchen_demonstrator.cpp
    test/test_cli_args.cpp)
  target_link_libraries(test_hmd_sim hmd_sim GTest::gtest_main)
  # The Panda's URDF against the kitchen MJCF, parsed with urdfdom (liburdfdom-dev).
  catkin_add_gtest(test_panda_urdf test/scenes/kitchen/test_panda_urdf.cpp)
  target_link_libraries(test_panda_urdf hmd_sim urdfdom_model GTest::gtest_main)
  catkin_add_gtest(test_family_includes test/test_family_includes.cpp)
  target_compile_definitions(test_family_includes PRIVATE
    HMD_SOURCE_ROOT="${CMAKE_CURRENT_SOURCE_DIR}/..")
  target_link_libraries(test_family_includes GTest::gtest_main)
  catkin_add_gtest(test_hmd_sim_dataset test/test_dataset_bag.cpp)
  target_link_libraries(test_hmd_sim_dataset hmd_sim_dataset GTest::gtest_main)
  # Runs scripts/dataset-steps on bags it writes.
  target_compile_definitions(test_hmd_sim_dataset PRIVATE HMD_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  find_package(rostest REQUIRED)
  add_rostest_gtest(test_sim_node test/sim_node.test test/test_sim_node.cpp)
  target_link_libraries(test_sim_node ${catkin_LIBRARIES})
  add_dependencies(test_sim_node sim_node ${catkin_EXPORTED_TARGETS})
  # One test binary, run once per locomotion scene by its own launch file.
  add_rostest_gtest(test_sim_node_locomotion test/sim_node_hopper.test
    test/test_sim_node_locomotion.cpp)
  target_link_libraries(test_sim_node_locomotion ${catkin_LIBRARIES})
  add_dependencies(test_sim_node_locomotion sim_node ${catkin_EXPORTED_TARGETS})
  add_rostest(test/sim_node_walker2d.test DEPENDENCIES test_sim_node_locomotion)
  add_rostest_gtest(test_sim_node_kitchen test/sim_node_kitchen.test test/test_sim_node_kitchen.cpp)
  target_link_libraries(test_sim_node_kitchen hmd_sim ${catkin_LIBRARIES})
  add_dependencies(test_sim_node_kitchen sim_node ${catkin_EXPORTED_TARGETS})
  add_rostest_gtest(test_replay_node test/replay_node.test test/test_replay_node.cpp)
  target_link_libraries(test_replay_node hmd_sim_dataset ${catkin_LIBRARIES})
  add_dependencies(test_replay_node replay_node ${catkin_EXPORTED_TARGETS})
  endif()
