cmake_minimum_required(VERSION 3.10)
project(pdr_launch)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(catkin REQUIRED COMPONENTS roscpp tf2_ros geometry_msgs nav_msgs pdr_sim)
catkin_package(CATKIN_DEPENDS roscpp tf2_ros geometry_msgs nav_msgs)

add_executable(static_transform src/static_transform_node.cpp)
target_include_directories(static_transform PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(static_transform ${catkin_LIBRARIES})

get_filename_component(PDR_LAUNCH_DIR "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # rviz with launch/pdr.rviz under Xvfb (scripts/test.sh starts it and sets DISPLAY): the map
  # and a path are drawn.
  add_rostest_gtest(test_rviz_screenshot test/rviz_screenshot.test test/test_rviz_screenshot.cpp)
  target_include_directories(test_rviz_screenshot PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_rviz_screenshot ${catkin_LIBRARIES})
  target_compile_definitions(test_rviz_screenshot PRIVATE
    PDR_RESULTS_DIR="${CATKIN_TEST_RESULTS_DIR}/pdr_launch")
endif()
