cmake_minimum_required(VERSION 3.10)
project(pdr_fusion)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(catkin REQUIRED COMPONENTS roscpp sensor_msgs pdr_msgs)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES pdr_fusion_core
  CATKIN_DEPENDS roscpp sensor_msgs pdr_msgs
  DEPENDS EIGEN3)

# ROS-free core: std + Eigen only.
add_library(pdr_fusion_core
  src/core/sensor_error_model.cpp)
target_include_directories(pdr_fusion_core PUBLIC include)
target_link_libraries(pdr_fusion_core PUBLIC Eigen3::Eigen)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_sensor_error_model test/test_sensor_error_model.cpp)
  target_link_libraries(test_sensor_error_model pdr_fusion_core gtest_main)
endif()

# --- calibration ---
# Static-interval detection, accelerometer and gyroscope calibration fits (ROS-free, in the core).
target_sources(pdr_fusion_core PRIVATE
  src/core/calibration/calibration_types.cpp
  src/core/calibration/robust_least_squares.cpp
  src/core/calibration/static_detector.cpp
  src/core/calibration/accel_calibration.cpp
  src/core/calibration/gyro_calibration.cpp)

if(CATKIN_ENABLE_TESTING)
  # Real recordings live beside the repository; resolve the .ws/src symlink first.
  get_filename_component(PDR_FUSION_REAL_DIR "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
  set(PDR_DATASETS_DIR "${PDR_FUSION_REAL_DIR}/../../shared/datasets")
  foreach(t static_detector accel gyro real_data)
    catkin_add_gtest(test_calibration_${t} test/test_calibration_${t}.cpp)
    target_link_libraries(test_calibration_${t} pdr_fusion_core gtest_main)
    target_include_directories(test_calibration_${t} PRIVATE test)
    target_compile_definitions(test_calibration_${t} PRIVATE PDR_DATASETS_DIR="${PDR_DATASETS_DIR}")
  endforeach()
endif()
# --- end calibration ---
