cmake_minimum_required(VERSION 3.10)
project(pdr_fusion)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Wpedantic)

# --- attitude and steps ---
find_package(catkin REQUIRED COMPONENTS roscpp sensor_msgs std_msgs pdr_msgs diagnostic_updater
  rosbag)
# --- end attitude and steps ---
find_package(Eigen3 REQUIRED)
# --- attitude and steps ---
find_package(yaml-cpp REQUIRED)
# --- end attitude and steps ---

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES pdr_fusion_core
  CATKIN_DEPENDS roscpp sensor_msgs pdr_msgs
  DEPENDS EIGEN3)

# ROS-free core: std + Eigen only.
add_library(pdr_fusion_core
  src/core/sensor_error_model.cpp
# --- attitude and steps ---
  src/core/attitude_filter.cpp
  src/core/heading_estimator.cpp
  src/core/moving_detector.cpp
  src/core/step_detector.cpp
  src/core/fusion_pipeline.cpp
  src/core/config_validation.cpp
  src/core/step_length_model.cpp
  src/core/dead_reckoning.cpp
# --- end attitude and steps ---
  )
target_include_directories(pdr_fusion_core PUBLIC include)
target_link_libraries(pdr_fusion_core PUBLIC Eigen3::Eigen)

# --- attitude and steps ---
# Thin ROS layer and the nodes.
add_library(pdr_fusion_ros
  src/ros/param_loader.cpp
  src/ros/attitude_ros.cpp
  src/ros/step_ros.cpp)
target_include_directories(pdr_fusion_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(pdr_fusion_ros PUBLIC pdr_fusion_core ${catkin_LIBRARIES})
add_dependencies(pdr_fusion_ros ${catkin_EXPORTED_TARGETS})

add_executable(attitude_node src/ros/attitude_node.cpp)
target_link_libraries(attitude_node pdr_fusion_ros)
add_executable(step_node src/ros/step_node.cpp)
target_link_libraries(step_node pdr_fusion_ros)

# Offline runner (moves to pdr_localization with the particle filter).
add_executable(pdr_offline src/tools/pdr_offline.cpp src/tools/recording_reader.cpp)
target_include_directories(pdr_offline PRIVATE src/tools ${catkin_INCLUDE_DIRS})
target_link_libraries(pdr_offline pdr_fusion_core yaml-cpp ${catkin_LIBRARIES})
add_dependencies(pdr_offline ${catkin_EXPORTED_TARGETS})

install(TARGETS attitude_node step_node pdr_offline
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# --- end attitude and steps ---

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_sensor_error_model test/test_sensor_error_model.cpp)
  target_link_libraries(test_sensor_error_model pdr_fusion_core gtest_main)

  # --- attitude and steps ---
  get_filename_component(PDR_FUSION_REAL_DIR "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
  set(PDR_DATASETS_DIR "${PDR_FUSION_REAL_DIR}/../../shared/datasets")
  add_library(pdr_fusion_test_support test/support/xsens_reader.cpp)
  target_include_directories(pdr_fusion_test_support PUBLIC test/support)
  target_link_libraries(pdr_fusion_test_support PUBLIC Eigen3::Eigen)
  foreach(t attitude_filter heading_estimator moving_detector step_detector fusion_pipeline
      config_validation step_length_model xsens_reader)
    catkin_add_gtest(test_${t} test/test_${t}.cpp)
    target_include_directories(test_${t} PRIVATE test)
    target_link_libraries(test_${t} pdr_fusion_core pdr_fusion_test_support gtest_main)
  endforeach()
  catkin_add_gtest(test_ipol_gait test/test_ipol_gait.cpp TIMEOUT 300)
  target_link_libraries(test_ipol_gait pdr_fusion_core pdr_fusion_test_support gtest_main)
  target_compile_definitions(test_ipol_gait PRIVATE PDR_DATASETS_DIR="${PDR_DATASETS_DIR}")
  catkin_add_gtest(test_pdr_offline test/test_pdr_offline.cpp)
  target_include_directories(test_pdr_offline PRIVATE test ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_pdr_offline pdr_fusion_core ${catkin_LIBRARIES} gtest_main)
  target_compile_definitions(test_pdr_offline PRIVATE
    PDR_OFFLINE_EXE="${CATKIN_DEVEL_PREFIX}/lib/pdr_fusion/pdr_offline")
  add_dependencies(test_pdr_offline pdr_offline)

  find_package(rostest REQUIRED)
  add_rostest_gtest(test_fusion_nodes test/fusion_nodes.test test/test_fusion_nodes.cpp)
  target_include_directories(test_fusion_nodes PRIVATE test ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_fusion_nodes pdr_fusion_core ${catkin_LIBRARIES})
  add_dependencies(test_fusion_nodes attitude_node step_node)
  # --- end attitude and steps ---
endif()

# --- attitude and steps ---
option(PDR_BUILD_BENCH "Build the Google Benchmark programs" OFF)
if(PDR_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_fusion bench/bench_fusion.cpp)
  target_link_libraries(bench_fusion pdr_fusion_core benchmark::benchmark)
endif()
# --- end attitude and steps ---
