cmake_minimum_required(VERSION 3.10)
project(pdr_driver C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(catkin REQUIRED COMPONENTS roscpp sensor_msgs std_msgs diagnostic_updater
  diagnostic_msgs rosbag pdr_msgs nodelet pluginlib)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES pdr_driver_core
  CATKIN_DEPENDS roscpp sensor_msgs std_msgs diagnostic_updater diagnostic_msgs rosbag pdr_msgs
  DEPENDS EIGEN3)

# The datasets folder beside the repository (the package is reached through a symlink).
get_filename_component(PDR_DRIVER_REAL_DIR "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
# ../shared/datasets relative to the repository root; a git worktree may sit one level deeper, so
# the nearest ancestor holding shared/datasets is used (tests skip when there is none).
get_filename_component(PDR_DATASETS_DIR "${PDR_DRIVER_REAL_DIR}/../../shared/datasets" ABSOLUTE)
set(_dir "${PDR_DRIVER_REAL_DIR}/..")
foreach(_up RANGE 3)
  get_filename_component(_dir "${_dir}/.." ABSOLUTE)
  if(EXISTS "${_dir}/shared/datasets")
    set(PDR_DATASETS_DIR "${_dir}/shared/datasets")
    break()
  endif()
endforeach()

# ROS-free core: std + Eigen (+ POSIX, libbluetooth and libsystemd's sd-bus for the transports).
add_library(pdr_driver_core
  src/core/sequence_tracker.cpp
  src/core/witmotion.cpp
  src/core/witmotion_commands.cpp
  src/core/pdr_parser.cpp
  src/core/csv_stream_parser.cpp
  src/core/csv_units.cpp
  src/core/decimal_number.cpp
  src/core/printable_text.cpp
  src/core/time_mapper.cpp
  src/core/byte_clock.cpp
  src/core/port_url.cpp
  src/core/transport.cpp
  src/core/ble_transport.cpp
  src/core/udp_transport.cpp
  src/core/driver_config.cpp
  src/core/text_table.cpp
  src/core/recordings/triad_merge.cpp
  src/core/recordings/csv_recording.cpp
  src/core/recordings/xsens_recording.cpp
  src/core/recordings/indoor_location_trace.cpp
  src/core/recordings/byte_log.cpp
  src/core/recordings/phone_app_presets.cpp
  src/core/recordings/phone_app_exports.cpp
  src/core/recordings/oxiod_sequence.cpp
  src/core/recordings/ipin_log.cpp
  src/core/recordings/recording_formats.cpp
  src/core/recordings/recording_options.cpp
  src/core/device_encoders.cpp
  src/core/command_line.cpp
  src/core/output_folder.cpp)
target_include_directories(pdr_driver_core PUBLIC include PRIVATE src/core)
target_link_libraries(pdr_driver_core PUBLIC Eigen3::Eigen PRIVATE bluetooth systemd)

# Thin ROS layer.
add_library(pdr_driver_ros src/ros/imu_driver.cpp)
target_include_directories(pdr_driver_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(pdr_driver_ros PUBLIC pdr_driver_core ${catkin_LIBRARIES})
add_dependencies(pdr_driver_ros ${catkin_EXPORTED_TARGETS})

add_executable(imu_driver src/ros/imu_driver_node.cpp)
target_link_libraries(imu_driver pdr_driver_ros)

# imu_driver as a nodelet (pdr_driver/ImuDriverNodelet in nodelet_plugins.xml): the same class.
add_library(pdr_driver_nodelets src/ros/imu_driver_nodelet.cpp)
# pluginlib's headers include boost/bind.hpp, which warns unless told where the placeholders live.
target_compile_definitions(pdr_driver_nodelets PRIVATE BOOST_BIND_GLOBAL_PLACEHOLDERS)
target_link_libraries(pdr_driver_nodelets pdr_driver_ros)
install(TARGETS pdr_driver_nodelets LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

add_executable(pdr_import src/ros/pdr_import_main.cpp)
target_include_directories(pdr_import PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(pdr_import pdr_driver_core ${catkin_LIBRARIES})
add_dependencies(pdr_import ${catkin_EXPORTED_TARGETS})

option(PDR_BUILD_BENCH "Build the Google Benchmark programs" OFF)
if(PDR_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_pdr_driver_parsers bench/bench_parsers.cpp)
  target_link_libraries(bench_pdr_driver_parsers pdr_driver_core benchmark::benchmark)
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_command_line test/test_command_line.cpp)
  target_link_libraries(test_command_line pdr_driver_core gtest_main)
  catkin_add_gtest(test_witmotion_parser test/test_witmotion_parser.cpp)
  target_link_libraries(test_witmotion_parser pdr_driver_core gtest_main)
  catkin_add_gtest(test_witmotion_commands test/test_witmotion_commands.cpp)
  target_link_libraries(test_witmotion_commands pdr_driver_core gtest_main)
  # The firmware encoder is C99: compile one user of it as strict C99.
  add_library(pdr_protocol_c99_user STATIC test/pdr_protocol_c99_user.c)
  target_include_directories(pdr_protocol_c99_user PRIVATE include)
  set_target_properties(pdr_protocol_c99_user PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
    C_EXTENSIONS OFF)
  catkin_add_gtest(test_pdr_parser test/test_pdr_parser.cpp)
  target_link_libraries(test_pdr_parser pdr_driver_core pdr_protocol_c99_user gtest_main)
  catkin_add_gtest(test_csv_stream_parser test/test_csv_stream_parser.cpp)
  target_link_libraries(test_csv_stream_parser pdr_driver_core gtest_main)
  catkin_add_gtest(test_time_mapper test/test_time_mapper.cpp)
  target_link_libraries(test_time_mapper pdr_driver_core gtest_main)
  catkin_add_gtest(test_byte_clock test/test_byte_clock.cpp)
  target_link_libraries(test_byte_clock pdr_driver_core gtest_main)
  catkin_add_gtest(test_driver_config test/test_driver_config.cpp)
  target_link_libraries(test_driver_config pdr_driver_core gtest_main)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch)
  add_executable(imu_driver_feed_test EXCLUDE_FROM_ALL test/imu_driver_feed_test.cpp)
  target_include_directories(imu_driver_feed_test PRIVATE include ${catkin_INCLUDE_DIRS})
  target_link_libraries(imu_driver_feed_test pdr_driver_core ${catkin_LIBRARIES} gtest)
  add_dependencies(imu_driver_feed_test ${catkin_EXPORTED_TARGETS})
  add_dependencies(tests imu_driver_feed_test)
  foreach(scenario witmotion pdr link_cut corrupt udp_csv csv)
    add_rostest(test/imu_driver_${scenario}.test DEPENDENCIES imu_driver imu_driver_feed_test)
  endforeach()
  add_rostest(test/imu_driver_bad_parameters.test DEPENDENCIES imu_driver)
  add_rostest(test/imu_driver_ble.test DEPENDENCIES imu_driver)
  catkin_add_gtest(test_recording_readers test/test_recording_readers.cpp)
  target_link_libraries(test_recording_readers pdr_driver_core gtest_main)
  target_compile_definitions(test_recording_readers PRIVATE PDR_DATASETS_DIR="${PDR_DATASETS_DIR}")
  catkin_add_gtest(test_text_table test/test_text_table.cpp)
  target_link_libraries(test_text_table pdr_driver_core gtest_main)
  catkin_add_gtest(test_ipin_log test/test_ipin_log.cpp)
  target_link_libraries(test_ipin_log pdr_driver_core gtest_main)
  catkin_add_gtest(test_recording_formats test/test_recording_formats.cpp)
  target_link_libraries(test_recording_formats pdr_driver_core gtest_main)
  catkin_add_gtest(test_pdr_import test/test_pdr_import.cpp)
  target_include_directories(test_pdr_import PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_pdr_import pdr_driver_core ${catkin_LIBRARIES} gtest_main)
  target_compile_definitions(test_pdr_import PRIVATE PDR_DATASETS_DIR="${PDR_DATASETS_DIR}"
    PDR_IMPORT_EXE="$<TARGET_FILE:pdr_import>")
  add_dependencies(test_pdr_import pdr_import)
  # pdr_driver/ros/bag_input.h (header-only) on bags written and damaged by the test.
  catkin_add_gtest(test_bag_input test/test_bag_input.cpp)
  target_include_directories(test_bag_input PRIVATE include ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_bag_input ${catkin_LIBRARIES} gtest_main)
  catkin_add_gtest(test_pdr_import_phone_apps test/test_pdr_import_phone_apps.cpp)
  target_include_directories(test_pdr_import_phone_apps PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_pdr_import_phone_apps ${catkin_LIBRARIES} gtest_main)
  target_compile_definitions(test_pdr_import_phone_apps PRIVATE
    PDR_IMPORT_EXE="$<TARGET_FILE:pdr_import>")
  add_dependencies(test_pdr_import_phone_apps pdr_import)
  catkin_add_gtest(test_device_encoders test/test_device_encoders.cpp)
  target_link_libraries(test_device_encoders pdr_driver_core gtest_main)
  catkin_add_gtest(test_transport test/test_transport.cpp)
  target_link_libraries(test_transport pdr_driver_core gtest_main)
  catkin_add_gtest(test_ble_transport test/test_ble_transport.cpp)
  target_link_libraries(test_ble_transport pdr_driver_core gtest_main)
  target_compile_definitions(test_ble_transport PRIVATE
    PDR_FAKE_BLUEZ="${CMAKE_CURRENT_SOURCE_DIR}/test/fake_bluez.py")
  catkin_add_gtest(test_udp_csv test/test_udp_csv.cpp)
  target_link_libraries(test_udp_csv pdr_driver_core gtest_main)
endif()
