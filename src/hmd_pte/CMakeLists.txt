cmake_minimum_required(VERSION 3.16)
project(hmd_pte)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS hmd_msgs hmd_sim hmd_planner roscpp std_msgs)
find_package(Torch REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES hmd_pte
  CATKIN_DEPENDS hmd_msgs hmd_sim hmd_planner roscpp std_msgs)

# ROS-free Progressive Trajectory Extension on the diffusion core.
add_library(hmd_pte
  src/pte_config.cpp
  src/kd_tree.cpp
  src/target_index.cpp
  src/bridge_check.cpp
  src/stitcher.cpp
  src/stitch_round.cpp
  src/round_stats.cpp
  src/pte_run.cpp
  src/pte_plots.cpp)
target_include_directories(hmd_pte PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(hmd_pte PUBLIC ${catkin_LIBRARIES} ${TORCH_LIBRARIES} ${OpenCV_LIBS})
add_dependencies(hmd_pte ${catkin_EXPORTED_TARGETS})

add_executable(hmd_pte_cli tools/hmd_pte.cpp)
set_target_properties(hmd_pte_cli PROPERTIES OUTPUT_NAME hmd_pte)
target_link_libraries(hmd_pte_cli hmd_pte)
add_executable(hmd_pte_plot tools/hmd_pte_plot.cpp)
target_link_libraries(hmd_pte_plot hmd_pte)
add_executable(hmd_pte_bench bench/pte_bench.cpp)
target_link_libraries(hmd_pte_bench hmd_pte)

add_library(hmd_pte_ros src/pte_node.cpp)
target_link_libraries(hmd_pte_ros PUBLIC hmd_pte ${catkin_LIBRARIES})
add_executable(pte_node nodes/pte_node_main.cpp)
target_link_libraries(pte_node hmd_pte_ros)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_hmd_pte test/test_pte.cpp test/test_target_index.cpp
                   test/test_pte_segments.cpp test/test_pte_kitchen.cpp)
  target_link_libraries(test_hmd_pte hmd_pte GTest::gtest_main)
  target_compile_definitions(test_hmd_pte PRIVATE HMD_PTE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    HMD_PLANNER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../hmd_planner")
  # Runs scripts/reproduce at a tiny scale with the tools built beside it.
  catkin_add_gtest(test_reproduce test/test_reproduce.cpp)
  target_link_libraries(test_reproduce hmd_pte GTest::gtest_main)
  target_compile_definitions(test_reproduce PRIVATE HMD_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(test_reproduce hmd_pte_cli hmd_train hmd_pack_model hmd_eval hmd_collect)

  catkin_add_gtest(test_committed_rows test/test_committed_rows.cpp)
  target_link_libraries(test_committed_rows GTest::gtest_main)
  target_compile_definitions(test_committed_rows PRIVATE HMD_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(test_committed_rows hmd_eval)

  find_package(rostest REQUIRED)
  add_rostest_gtest(test_pte_node test/pte_node.test test/test_pte_node.cpp)
  target_link_libraries(test_pte_node hmd_pte ${catkin_LIBRARIES})
  add_dependencies(test_pte_node pte_node ${catkin_EXPORTED_TARGETS})
  target_compile_definitions(test_pte_node PRIVATE
    PTE_NODE_BIN="$<TARGET_FILE:pte_node>"
    PTE_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models/maze2d-large-pte")
endif()
