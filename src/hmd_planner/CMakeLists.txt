cmake_minimum_required(VERSION 3.16)
project(hmd_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  hmd_msgs hmd_sim roscpp nav_msgs visualization_msgs geometry_msgs actionlib actionlib_msgs tf2_ros)
find_package(Torch REQUIRED)
find_package(yaml-cpp REQUIRED)
# cblas_sgemm for the lean U-Net forward: libblas.so.3 is OpenBLAS (scripts/install-deps).
find_package(BLAS REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES hmd_diffusion
  CATKIN_DEPENDS hmd_msgs hmd_sim roscpp nav_msgs visualization_msgs geometry_msgs actionlib)

# ROS-free diffusion core (LibTorch). Reads datasets through hmd_sim_dataset (rosbag, no master).
add_library(hmd_diffusion
  src/diffusion/temporal_unet.cpp
  src/guidance/value_function.cpp
  src/guidance/value_guide.cpp
  src/diffusion/diffusion_schedule.cpp
  src/diffusion/inpainting.cpp
  src/diffusion/gaussian_diffusion.cpp
  src/diffusion/normalizer.cpp
  src/diffusion/mlp_heads.cpp
  src/diffusion/precision.cpp
  src/diffusion/lean_unet.cpp
  src/diffusion/lean_layers.cpp
  src/diffusion/training_mish.cpp
  src/guidance/lean_value_gradient.cpp
  src/diffusion/lean_products.cpp
  src/diffusion/lean_products_avx512.cpp
  src/diffusion/lean_products_avx2.cpp
  src/training/trajectory_dataset.cpp
  src/training/training_objective.cpp
  src/training/trainer.cpp
  src/training/training_recipe.cpp
  src/training/value_objective.cpp
  src/training/data_parallel.cpp
  src/training/continuous_join.cpp
  src/training/plan_validity.cpp
  src/planning/model_files.cpp
  src/planning/trained_models.cpp
  src/planning/planner.cpp
  src/planning/recursive_planner.cpp
  src/planning/planner_loader.cpp
  src/planning/route_keeper.cpp
  src/control/plan_follower.cpp
  src/control/action_controllers.cpp
  src/control/controller.cpp
  src/control/closed_loop.cpp
  src/evaluation/evaluation.cpp
  src/evaluation/episode_journal.cpp
  src/rl/replay_buffer.cpp
  src/rl/sac_agent.cpp
  src/rl/sac_trainer.cpp
  src/rl/policy_collector.cpp)
# One translation unit per instruction set for the lean U-Net's kernels; lean_products.cpp
# calls the ones cpuid reports, so the library runs on any x86-64.
set_source_files_properties(src/diffusion/lean_products_avx512.cpp PROPERTIES
  COMPILE_OPTIONS "-mavx512f;-mf16c;-mfma")
set_source_files_properties(src/diffusion/lean_products_avx2.cpp PROPERTIES
  COMPILE_OPTIONS "-mavx2;-mf16c;-mfma")
# Without trapping math GCC may compute both sides of a select (Mish's large-input branch, the
# exponential's clamps), so lean::affineMish vectorises; nothing here reads floating-point
# exception flags. Without contraction the scalar and vector loops do the same operations per
# value: GCC fused different multiply-adds into FMAs in the two, and a loop takes its scalar
# form when its input and output lie closer than one vector, so the same windows' value
# gradient differed by a rounding with the heap's layout (a resumed evaluation did not repeat
# its episodes). Cost within noise: hmd_locomotion_bench --repeats 50 gave HM-Diffuser-X 45.3 Hz
# with it, 46.4 without (one run each).
set_source_files_properties(src/diffusion/lean_layers.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-trapping-math;-ffp-contract=off")
# The lean U-Net splits its larger products over LibTorch's intra-op threads with
# at::parallel_for, whose OpenMP backend (Debian's LibTorch uses libgomp) is a pragma in the
# header: compiled without -fopenmp (OpenMP::OpenMP_CXX, below) every split runs on the calling
# thread.
find_package(OpenMP REQUIRED)
target_include_directories(hmd_diffusion PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(hmd_diffusion PUBLIC ${TORCH_LIBRARIES} yaml-cpp ${catkin_LIBRARIES}
  PRIVATE ${BLAS_LIBRARIES} OpenMP::OpenMP_CXX)

add_dependencies(hmd_diffusion ${catkin_EXPORTED_TARGETS})

add_executable(hmd_train tools/hmd_train.cpp)
target_compile_definitions(hmd_train PRIVATE HMD_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hmd_train hmd_diffusion)
add_executable(hmd_policy tools/hmd_policy.cpp)
target_link_libraries(hmd_policy hmd_diffusion)
add_executable(hmd_collect_policy tools/hmd_collect_policy.cpp)
target_compile_definitions(hmd_collect_policy PRIVATE
  HMD_POLICY_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models/policies")
target_link_libraries(hmd_collect_policy hmd_diffusion)
add_executable(hmd_pack_model tools/hmd_pack_model.cpp)
target_link_libraries(hmd_pack_model hmd_diffusion)
add_executable(hmd_head_error tools/hmd_head_error.cpp)
target_link_libraries(hmd_head_error hmd_diffusion)
add_executable(hmd_eval tools/hmd_eval.cpp)
target_link_libraries(hmd_eval hmd_diffusion)
add_executable(hmd_planner_bench bench/planner_bench.cpp)
target_link_libraries(hmd_planner_bench hmd_diffusion)
add_executable(hmd_locomotion_bench bench/locomotion_bench.cpp)
target_link_libraries(hmd_locomotion_bench hmd_diffusion)

add_library(hmd_planner_ros
  src/ros/planner_node.cpp src/ros/plan_messages.cpp src/ros/controller_node.cpp)
target_link_libraries(hmd_planner_ros PUBLIC hmd_diffusion ${catkin_LIBRARIES})
foreach(node planner_node controller_node maze2d_demo_node locomotion_demo_node)
  add_executable(${node} nodes/${node}_main.cpp)
  target_link_libraries(${node} hmd_planner_ros)
endforeach()
add_executable(plan_client_example nodes/plan_client_example_main.cpp)
target_link_libraries(plan_client_example ${catkin_LIBRARIES})
add_dependencies(plan_client_example ${catkin_EXPORTED_TARGETS})

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(hmd_diffusion_bench bench/diffusion_bench.cpp)
  target_link_libraries(hmd_diffusion_bench hmd_diffusion benchmark::benchmark)
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_hmd_diffusion
    test/test_temporal_unet.cpp
    test/test_lean_unet.cpp
    test/test_lean_products.cpp
    test/test_lean_value_gradient.cpp
    test/test_gaussian_diffusion.cpp
    test/test_normalizer_dataset.cpp
    test/test_trainer.cpp
    test/test_model_files.cpp
    test/test_data_parallel.cpp
    test/test_planners.cpp
    test/test_value_guidance.cpp
    test/test_locomotion_control.cpp
    test/test_sac.cpp
    test/test_policy_collector.cpp)
  target_link_libraries(test_hmd_diffusion hmd_diffusion GTest::gtest_main)
  # test_lean_unet.cpp checks every model shipped under src/.
  target_compile_definitions(test_hmd_diffusion PRIVATE HMD_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  # Runs scripts/train-planner, which trains with the hmd_train built beside it.
  catkin_add_gtest(test_train_planner test/test_train_planner.cpp)
  target_link_libraries(test_train_planner hmd_diffusion GTest::gtest_main)
  target_compile_definitions(test_train_planner PRIVATE HMD_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(test_train_planner hmd_train)

  find_package(rostest REQUIRED)
  add_rostest_gtest(test_planner_node test/planner_node.test test/test_planner_node.cpp)
  target_compile_definitions(test_planner_node PRIVATE
    PLANNER_NODE_BIN="$<TARGET_FILE:planner_node>")
  target_link_libraries(test_planner_node ${catkin_LIBRARIES})
  add_dependencies(test_planner_node planner_node ${catkin_EXPORTED_TARGETS})

  add_rostest_gtest(test_go_to_goal test/go_to_goal.test test/test_go_to_goal.cpp)
  target_link_libraries(test_go_to_goal hmd_diffusion ${catkin_LIBRARIES})
  add_dependencies(test_go_to_goal planner_node controller_node ${catkin_EXPORTED_TARGETS})
  add_rostest(test/go_to_goal_replanning.test DEPENDENCIES test_go_to_goal)
  add_rostest_gtest(test_run_episode test/run_episode.test test/test_run_episode.cpp)
  target_link_libraries(test_run_episode hmd_diffusion ${catkin_LIBRARIES})
  target_compile_definitions(test_run_episode PRIVATE HMD_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(test_run_episode planner_node controller_node ${catkin_EXPORTED_TARGETS})
  add_rostest_gtest(test_kitchen_episode test/kitchen_episode.test test/test_kitchen_episode.cpp)
  target_link_libraries(test_kitchen_episode hmd_diffusion ${catkin_LIBRARIES})
  target_compile_definitions(test_kitchen_episode PRIVATE HMD_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(test_kitchen_episode planner_node controller_node ${catkin_EXPORTED_TARGETS})
endif()
