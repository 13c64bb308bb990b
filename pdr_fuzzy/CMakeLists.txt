cmake_minimum_required(VERSION 3.10)
project(pdr_fuzzy)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(catkin REQUIRED COMPONENTS roscpp roslib pdr_msgs diagnostic_updater diagnostic_msgs
  rosbag sensor_msgs pdr_fusion pdr_driver nodelet pluginlib)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES pdr_fuzzy_core
  CATKIN_DEPENDS roscpp roslib pdr_msgs diagnostic_updater diagnostic_msgs
  DEPENDS EIGEN3)

# ROS-free core: std + Eigen + yaml-cpp only.
add_library(pdr_fuzzy_core
  src/core/membership_function.cpp
  src/core/rule_base.cpp
  src/core/mamdani_engine.cpp
  src/core/rule_base_io.cpp
  src/core/rule_base_yaml.cpp
  src/core/rule_base_fll.cpp
  src/core/step_length_estimator.cpp
  src/core/step_length_tuning.cpp)
target_include_directories(pdr_fuzzy_core PUBLIC include PRIVATE src/core)
target_link_libraries(pdr_fuzzy_core PUBLIC Eigen3::Eigen yaml-cpp)

# pdr_fuzzy_io: the steps CSV the tuning tool reads; no ROS. pdr_driver_core: how the suite's
# readers quote a file's text and read its numbers (printable_text.h, decimal_number.h).
add_library(pdr_fuzzy_io src/io/steps_csv.cpp)
target_include_directories(pdr_fuzzy_io PUBLIC include PRIVATE ${pdr_driver_INCLUDE_DIRS})
target_link_libraries(pdr_fuzzy_io PUBLIC pdr_fuzzy_core PRIVATE ${pdr_driver_LIBRARIES})

get_filename_component(PDR_FUZZY_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)

# Thin ROS layer and the node.
add_library(pdr_fuzzy_ros src/ros/step_length_ros.cpp)
target_include_directories(pdr_fuzzy_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(pdr_fuzzy_ros PUBLIC pdr_fuzzy_core ${catkin_LIBRARIES})
add_dependencies(pdr_fuzzy_ros ${catkin_EXPORTED_TARGETS})
add_executable(step_length_node src/step_length_node.cpp)
target_link_libraries(step_length_node pdr_fuzzy_ros)

# step_length_node as a nodelet (pdr_fuzzy/StepLengthNodelet in nodelet_plugins.xml).
add_library(pdr_fuzzy_nodelets src/ros/step_length_nodelet.cpp)
# pluginlib's headers include boost/bind.hpp, which warns unless told where the placeholders live.
target_compile_definitions(pdr_fuzzy_nodelets PRIVATE BOOST_BIND_GLOBAL_PLACEHOLDERS)
target_link_libraries(pdr_fuzzy_nodelets pdr_fuzzy_ros)
install(TARGETS pdr_fuzzy_nodelets LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# Tools (./pdr tune-step-length finds them in devel/lib/pdr_fuzzy).
# Reads steps.csv, raw IMU CSV and bags (step events, or imu/data_raw through pdr_fusion's pipeline).
add_executable(pdr_tune_step_length src/tools/tune_step_length.cpp src/tools/walk_recording.cpp)
target_include_directories(pdr_tune_step_length PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(pdr_tune_step_length pdr_fuzzy_io ${catkin_LIBRARIES})
add_dependencies(pdr_tune_step_length ${catkin_EXPORTED_TARGETS})
target_compile_definitions(pdr_tune_step_length PRIVATE
  PDR_FUZZY_DEFAULT_BASE="${PDR_FUZZY_SOURCE_DIR}/config/default_adult.yaml")
set_target_properties(pdr_tune_step_length PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_membership_function test/test_membership_function.cpp)
  target_link_libraries(test_membership_function pdr_fuzzy_core gtest_main)
  catkin_add_gtest(test_mamdani_engine test/test_mamdani_engine.cpp)
  target_link_libraries(test_mamdani_engine pdr_fuzzy_core gtest_main)
  catkin_add_gtest(test_rule_base_io test/test_rule_base_io.cpp)
  target_link_libraries(test_rule_base_io pdr_fuzzy_core gtest_main)
  target_compile_definitions(test_rule_base_io PRIVATE
    PDR_FUZZY_CONFIG_DIR="${PDR_FUZZY_SOURCE_DIR}/config")
  catkin_add_gtest(test_rule_base_corruption test/test_rule_base_corruption.cpp)
  target_link_libraries(test_rule_base_corruption pdr_fuzzy_core gtest_main)
  target_compile_definitions(test_rule_base_corruption PRIVATE
    PDR_FUZZY_CONFIG_DIR="${PDR_FUZZY_SOURCE_DIR}/config")
  catkin_add_gtest(test_step_length_estimator test/test_step_length_estimator.cpp)
  target_link_libraries(test_step_length_estimator pdr_fuzzy_core gtest_main)
  target_compile_definitions(test_step_length_estimator PRIVATE
    PDR_FUZZY_CONFIG_DIR="${PDR_FUZZY_SOURCE_DIR}/config")
  catkin_add_gtest(test_step_length_tuning test/test_step_length_tuning.cpp)
  target_link_libraries(test_step_length_tuning pdr_fuzzy_core gtest_main)
  target_compile_definitions(test_step_length_tuning PRIVATE
    PDR_FUZZY_CONFIG_DIR="${PDR_FUZZY_SOURCE_DIR}/config")
  catkin_add_gtest(test_steps_csv test/test_steps_csv.cpp)
  target_link_libraries(test_steps_csv pdr_fuzzy_io gtest_main)
  catkin_add_gtest(test_tune_tool test/test_tune_tool.cpp)
  target_include_directories(test_tune_tool PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_tune_tool pdr_fuzzy_io ${catkin_LIBRARIES} gtest_main)
  add_dependencies(test_tune_tool pdr_tune_step_length ${catkin_EXPORTED_TARGETS})
  # The simulator's tool makes the bags the test tunes from (run, not linked: pdr_sim is only
  # needed at test time).
  target_compile_definitions(test_tune_tool PRIVATE
    PDR_TUNE_TOOL="$<TARGET_FILE:pdr_tune_step_length>"
    PDR_SIMULATE="${CATKIN_DEVEL_PREFIX}/lib/pdr_sim/pdr_simulate"
    PDR_FUZZY_DEFAULT_BASE="${PDR_FUZZY_SOURCE_DIR}/config/default_adult.yaml")
  # Real walks (skips, saying so, without ../shared/datasets).
  get_filename_component(PDR_DATASETS_DIR "${PDR_FUZZY_SOURCE_DIR}/../../shared/datasets" ABSOLUTE)
  add_library(pdr_fuzzy_ipol_trials STATIC test/ipol_trials.cpp)
  target_link_libraries(pdr_fuzzy_ipol_trials PUBLIC pdr_fuzzy_core)
  target_compile_definitions(pdr_fuzzy_ipol_trials PRIVATE PDR_DATASETS_DIR="${PDR_DATASETS_DIR}")
  catkin_add_gtest(test_ipol_walks test/test_ipol_walks.cpp)
  target_link_libraries(test_ipol_walks pdr_fuzzy_ipol_trials gtest_main)
  target_compile_definitions(test_ipol_walks PRIVATE
    PDR_FUZZY_CONFIG_DIR="${PDR_FUZZY_SOURCE_DIR}/config")
  # What the pelvis's rotations and horizontal accelerations (pdr_fusion's pipeline) say about
  # the step length (an analysis, not a method: figures only).
  catkin_add_gtest(test_ipol_pelvis test/test_ipol_pelvis.cpp test/pelvis_features.cpp)
  target_link_libraries(test_ipol_pelvis pdr_fuzzy_ipol_trials ${catkin_LIBRARIES} gtest_main)
  target_include_directories(test_ipol_pelvis PRIVATE ${catkin_INCLUDE_DIRS})
  catkin_add_gtest(test_conversions test/test_conversions.cpp)
  target_link_libraries(test_conversions pdr_fuzzy_ros gtest_main)
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_step_length_node test/step_length_node.test test/test_step_length_node.cpp)
  target_include_directories(test_step_length_node PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_step_length_node ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  add_dependencies(test_step_length_node step_length_node ${catkin_EXPORTED_TARGETS})
  target_compile_definitions(test_step_length_node PRIVATE
    STEP_LENGTH_NODE="$<TARGET_FILE:step_length_node>")
  add_rostest(test/step_length_node_weinberg.test DEPENDENCIES test_step_length_node)
  # With use_sim_time and the test's clock: diagnostics every ~diagnostic_period.
  add_rostest_gtest(test_step_length_diagnostic_period test/step_length_diagnostic_period.test
    test/test_step_length_diagnostic_period.cpp)
  target_include_directories(test_step_length_diagnostic_period PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_step_length_diagnostic_period ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  add_dependencies(test_step_length_diagnostic_period step_length_node
    ${catkin_EXPORTED_TARGETS})
  # Runs /usr/bin/fuzzylite (Debian package fuzzylite) as an oracle; skips when it is absent.
  catkin_add_gtest(test_fuzzylite_conformance test/test_fuzzylite_conformance.cpp)
  target_link_libraries(test_fuzzylite_conformance pdr_fuzzy_core gtest_main)
  target_compile_definitions(test_fuzzylite_conformance PRIVATE
    PDR_FUZZY_CONFIG_DIR="${PDR_FUZZY_SOURCE_DIR}/config")
endif()

# Benchmarks (make bench / -DPDR_BUILD_BENCH=ON); they measure, tests never assert timing.
option(PDR_BUILD_BENCH "Build the Google Benchmark programs" OFF)
if(PDR_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_step_length bench/bench_step_length.cpp)
  target_link_libraries(bench_step_length pdr_fuzzy_core benchmark::benchmark)
  target_compile_definitions(bench_step_length PRIVATE
    PDR_FUZZY_CONFIG_DIR="${PDR_FUZZY_SOURCE_DIR}/config")
  set_target_properties(bench_step_length PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
endif()
