cmake_minimum_required(VERSION 3.10)
project(pdr_fusion)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Wpedantic)

# pdr_driver: its ROS layer's MessagePool, shared by the fusion nodes.
find_package(catkin REQUIRED COMPONENTS roscpp sensor_msgs std_msgs pdr_msgs pdr_driver
  diagnostic_updater rosbag nodelet pluginlib)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES pdr_fusion_core pdr_fusion_io pdr_fusion_building pdr_fusion_building_ros
  CATKIN_DEPENDS roscpp sensor_msgs pdr_msgs pdr_driver
  DEPENDS EIGEN3)

# ROS-free core: std + Eigen only. The sensor error model, attitude, heading, moving detection,
# steps and the pipeline that chains them; static-interval detection and the calibration fits.
add_library(pdr_fusion_core
  src/core/sensor_error_model.cpp
  src/core/attitude_filter.cpp
  src/core/heading_estimator.cpp
  src/core/moving_detector.cpp
  src/core/step_detector.cpp
  src/core/step_field.cpp
  src/core/forward_axis_estimator.cpp
  src/core/fusion_pipeline.cpp
  src/core/config_validation.cpp
  src/core/hard_iron.cpp
  src/core/running_hard_iron.cpp
  src/core/calibration/calibration_types.cpp
  src/core/calibration/robust_least_squares.cpp
  src/core/calibration/static_detector.cpp
  src/core/calibration/accel_calibration.cpp
  src/core/calibration/gyro_calibration.cpp)
target_include_directories(pdr_fusion_core PUBLIC include)
target_link_libraries(pdr_fusion_core PUBLIC Eigen3::Eigen)
# The per-sample code (bench/bench_fusion.cpp): -O3 in optimised builds (it inlines Eigen's
# quaternion-vector products and the window helpers that -O2 calls out of line; about 4 % fewer
# instructions per sample). No -ffast-math and no -march: the results are bit for bit those of
# -O2 and the library runs on any x86-64. -fno-semantic-interposition lets calls inside the
# library skip the PLT (nobody interposes these symbols). -fno-math-errno: a square root is the
# instruction alone, without the test for a negative argument and the call that would set errno
# (nothing here reads errno; the results are the same).
set_source_files_properties(
  src/core/sensor_error_model.cpp src/core/attitude_filter.cpp src/core/heading_estimator.cpp
  src/core/moving_detector.cpp src/core/step_detector.cpp src/core/step_field.cpp
  src/core/forward_axis_estimator.cpp src/core/fusion_pipeline.cpp PROPERTIES COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(pdr_fusion_core PRIVATE -fno-semantic-interposition -fno-math-errno)
endif()

# pdr_fusion_io: calibration files (recordings in, YAML out and back, PNG plot) and the hard-iron
# offset file and store; std + yaml-cpp +
# libpng, no ROS. Linked by pdr_calibrate, the attitude node and the offline runner.
add_library(pdr_fusion_io
  src/io/calibration_io.cpp
  src/io/mag_offset_file.cpp
  src/io/mag_offset_store.cpp
  src/io/norm_error_plot.cpp)
# pdr_driver_core: the recordings are read by its table reader (pdr_driver/text_table.h).
target_include_directories(pdr_fusion_io PUBLIC include PRIVATE ${pdr_driver_INCLUDE_DIRS})
target_link_libraries(pdr_fusion_io PUBLIC pdr_fusion_core yaml-cpp
  PRIVATE PNG::PNG ${pdr_driver_LIBRARIES})

# building.yaml (pdr_fit_building's constants of a building): read and written, and the node
# parameters it sets; std + yaml-cpp (+ the core: the step method names), no ROS. Here, in the lowest package that every node reading
# it depends on: the attitude and step nodes, step_length_node, the particle filter, pdr_offline.
add_library(pdr_fusion_building src/io/building_yaml.cpp src/io/building_params.cpp)
target_include_directories(pdr_fusion_building PUBLIC include)
target_link_libraries(pdr_fusion_building PUBLIC pdr_fusion_core yaml-cpp)
# ~building_file on a node's parameters (every package's ROS layer links it).
add_library(pdr_fusion_building_ros src/ros/building_overrides.cpp)
target_include_directories(pdr_fusion_building_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(pdr_fusion_building_ros PUBLIC pdr_fusion_building ${catkin_LIBRARIES})
add_dependencies(pdr_fusion_building_ros ${catkin_EXPORTED_TARGETS})

# Thin ROS layer, the nodes, and the same classes as nodelets (pdr_fusion/AttitudeNodelet,
# pdr_fusion/StepNodelet in nodelet_plugins.xml). The offline runner (pdr_offline) is in
# pdr_localization, with the particle filter.
add_library(pdr_fusion_ros
  src/ros/param_loader.cpp
  src/ros/attitude_ros.cpp
  src/ros/step_ros.cpp)
target_include_directories(pdr_fusion_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(pdr_fusion_ros PUBLIC pdr_fusion_core pdr_fusion_io pdr_fusion_building_ros
  ${catkin_LIBRARIES})
add_dependencies(pdr_fusion_ros ${catkin_EXPORTED_TARGETS})

add_executable(attitude_node src/ros/attitude_node.cpp)
target_link_libraries(attitude_node pdr_fusion_ros)
add_executable(step_node src/ros/step_node.cpp)
target_link_libraries(step_node pdr_fusion_ros)
add_library(pdr_fusion_nodelets src/ros/fusion_nodelets.cpp)
# pluginlib's headers include boost/bind.hpp, which warns unless told where the placeholders live.
target_compile_definitions(pdr_fusion_nodelets PRIVATE BOOST_BIND_GLOBAL_PLACEHOLDERS)
target_link_libraries(pdr_fusion_nodelets pdr_fusion_ros)

# The calibration tool (reads bags through the rosbag C++ API).
add_executable(pdr_calibrate src/tools/calibrate_main.cpp)
target_include_directories(pdr_calibrate PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(pdr_calibrate pdr_fusion_io ${catkin_LIBRARIES})

install(TARGETS attitude_node step_node pdr_calibrate
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS pdr_fusion_nodelets LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Real recordings beside the repository (the package is reached through a symlink); tests that
  # need them skip with a message when the folder is absent.
  get_filename_component(PDR_FUSION_REAL_DIR "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
  set(PDR_DATASETS_DIR "${PDR_FUSION_REAL_DIR}/../../shared/datasets")
  add_library(pdr_fusion_test_support test/support/xsens_reader.cpp test/support/ipol_trials.cpp)
  target_include_directories(pdr_fusion_test_support PUBLIC test/support)
  target_link_libraries(pdr_fusion_test_support PUBLIC Eigen3::Eigen)

  catkin_add_gtest(test_sensor_error_model test/test_sensor_error_model.cpp)
  target_link_libraries(test_sensor_error_model pdr_fusion_core gtest_main)
  foreach(t attitude_filter heading_estimator moving_detector step_detector step_field
      forward_axis_estimator fusion_pipeline config_validation xsens_reader sliding_window bounded_history sin_cos
      hard_iron running_hard_iron)
    catkin_add_gtest(test_${t} test/test_${t}.cpp)
    target_include_directories(test_${t} PRIVATE test)
    target_link_libraries(test_${t} pdr_fusion_core pdr_fusion_test_support gtest_main)
  endforeach()
  foreach(t ipol_gait forward_axis_ipol)
    catkin_add_gtest(test_${t} test/test_${t}.cpp)
    target_link_libraries(test_${t} pdr_fusion_core pdr_fusion_test_support gtest_main)
    target_compile_definitions(test_${t} PRIVATE PDR_DATASETS_DIR="${PDR_DATASETS_DIR}")
  endforeach()

  foreach(t static_detector accel gyro real_data)
    catkin_add_gtest(test_calibration_${t} test/test_calibration_${t}.cpp)
    target_link_libraries(test_calibration_${t} pdr_fusion_core gtest_main)
    target_include_directories(test_calibration_${t} PRIVATE test)
    target_compile_definitions(test_calibration_${t} PRIVATE PDR_DATASETS_DIR="${PDR_DATASETS_DIR}")
  endforeach()

  catkin_add_gtest(test_building_params test/test_building_params.cpp)
  target_link_libraries(test_building_params pdr_fusion_building gtest_main)

  # The calibration tool as a user runs it.
  set(PDR_CALIBRATE_EXE "${CATKIN_DEVEL_PREFIX}/lib/pdr_fusion/pdr_calibrate")
  catkin_add_gtest(test_calibration_io test/test_calibration_io.cpp)
  target_link_libraries(test_calibration_io pdr_fusion_io gtest_main)
  target_include_directories(test_calibration_io PRIVATE test)
  target_compile_definitions(test_calibration_io PRIVATE PDR_CALIBRATE_EXE="${PDR_CALIBRATE_EXE}"
    PDR_DATASETS_DIR="${PDR_DATASETS_DIR}")
  add_dependencies(test_calibration_io pdr_calibrate)
  foreach(t mag_offset_file mag_offset_store)
    catkin_add_gtest(test_${t} test/test_${t}.cpp)
    target_link_libraries(test_${t} pdr_fusion_io gtest_main)
  endforeach()
  catkin_add_gtest(test_calibration_independent test/test_calibration_independent.cpp)
  target_link_libraries(test_calibration_independent yaml-cpp gtest_main)
  target_compile_definitions(test_calibration_independent PRIVATE
    PDR_CALIBRATE_EXE="${PDR_CALIBRATE_EXE}" PDR_TEST_DIR="${PDR_FUSION_REAL_DIR}/test"
    PDR_DATASETS_DIR="${PDR_DATASETS_DIR}")
  add_dependencies(test_calibration_independent pdr_calibrate)
  catkin_add_gtest(test_calibration_tool_bag test/test_calibration_tool_bag.cpp)
  target_include_directories(test_calibration_tool_bag PRIVATE test ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_calibration_tool_bag pdr_fusion_core yaml-cpp ${catkin_LIBRARIES}
    gtest_main)
  target_compile_definitions(test_calibration_tool_bag PRIVATE
    PDR_CALIBRATE_EXE="${PDR_CALIBRATE_EXE}")
  add_dependencies(test_calibration_tool_bag pdr_calibrate)

  # The nodes under a master.
  find_package(rostest REQUIRED)
  catkin_add_gtest(test_imu_mag_sync test/test_imu_mag_sync.cpp)
  target_include_directories(test_imu_mag_sync PRIVATE include ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_imu_mag_sync Eigen3::Eigen ${catkin_LIBRARIES} gtest_main)
  catkin_add_gtest(test_step_rate_task test/test_step_rate_task.cpp)
  target_include_directories(test_step_rate_task PRIVATE include ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_step_rate_task ${catkin_LIBRARIES} gtest_main)
  add_rostest_gtest(test_fusion_nodes test/fusion_nodes.test test/test_fusion_nodes.cpp)
  target_include_directories(test_fusion_nodes PRIVATE test ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_fusion_nodes pdr_fusion_core ${catkin_LIBRARIES})
  add_dependencies(test_fusion_nodes attitude_node step_node)
  add_rostest_gtest(test_attitude_calibration test/attitude_calibration.test
                    test/test_attitude_calibration.cpp)
  target_include_directories(test_attitude_calibration PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_attitude_calibration pdr_fusion_core ${catkin_LIBRARIES})
  add_dependencies(test_attitude_calibration attitude_node ${catkin_EXPORTED_TARGETS})
  add_rostest(test/fusion_bad_parameters.test DEPENDENCIES attitude_node step_node)
endif()

option(PDR_BUILD_BENCH "Build the Google Benchmark programs (make bench)" OFF)
if(PDR_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_fusion bench/bench_fusion.cpp)
  target_link_libraries(bench_fusion pdr_fusion_core benchmark::benchmark)
  add_executable(bench_calibration bench/bench_calibration.cpp)
  target_link_libraries(bench_calibration pdr_fusion_core benchmark::benchmark)
  target_include_directories(bench_calibration PRIVATE test)
endif()
