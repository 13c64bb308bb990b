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
