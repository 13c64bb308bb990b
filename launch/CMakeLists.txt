cmake_minimum_required(VERSION 3.10)
project(pdr_launch)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(catkin REQUIRED COMPONENTS roscpp rosbag tf2_ros geometry_msgs nav_msgs sensor_msgs
  std_msgs visualization_msgs diagnostic_msgs roslaunch nodelet pdr_msgs pdr_sim pdr_driver
  pdr_localization pdr_fusion pdr_fuzzy)
catkin_package(CATKIN_DEPENDS roscpp tf2_ros geometry_msgs nav_msgs)

add_executable(static_transform src/static_transform_node.cpp)
target_include_directories(static_transform PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(static_transform ${catkin_LIBRARIES})

# pdr_demo_summary: the demo's result bag against the simulator's truth (summary, CSVs, PNG).
add_executable(pdr_demo_summary src/demo_summary_main.cpp)
target_include_directories(pdr_demo_summary PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(pdr_demo_summary ${catkin_LIBRARIES})
add_dependencies(pdr_demo_summary ${catkin_EXPORTED_TARGETS})

# pdr_report: figures and a Markdown summary of a result bag. pdr_launch_core is ROS-free (the
# figures and the summary); the bag reader is the ROS side.
find_package(Eigen3 REQUIRED)
add_library(pdr_launch_core src/core/bitmap_font.cpp src/core/chart.cpp src/core/report.cpp
  src/core/reference_points.cpp src/core/step_trail.cpp)
# pdr_driver_core: how the readers quote a file's text (pdr_driver/printable_text.h).
target_include_directories(pdr_launch_core PUBLIC include ${pdr_localization_INCLUDE_DIRS}
  PRIVATE ${pdr_driver_INCLUDE_DIRS})
target_link_libraries(pdr_launch_core PUBLIC Eigen3::Eigen ${pdr_localization_LIBRARIES}
  PRIVATE ${pdr_driver_LIBRARIES})
add_executable(pdr_report src/report_main.cpp src/ros/report_bag_reader.cpp)
target_include_directories(pdr_report PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(pdr_report pdr_launch_core ${catkin_LIBRARIES})
add_dependencies(pdr_report ${catkin_EXPORTED_TARGETS})

# rviz_markers: step markers with their lengths and the IMU's tilt for pdr.rviz (the kept steps
# are pdr_launch_core's StepTrail, their messages StepMarkers).
add_executable(rviz_markers src/rviz_markers_node.cpp src/ros/step_markers.cpp)
target_include_directories(rviz_markers PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(rviz_markers pdr_launch_core ${catkin_LIBRARIES})
add_dependencies(rviz_markers ${catkin_EXPORTED_TARGETS})

# nodelet_pipeline: a nodelet manager that loads the pipeline's nodelets itself (one process).
add_executable(nodelet_pipeline src/nodelet_pipeline_node.cpp)
target_include_directories(nodelet_pipeline PRIVATE ${catkin_INCLUDE_DIRS})
target_compile_definitions(nodelet_pipeline PRIVATE BOOST_BIND_GLOBAL_PLACEHOLDERS)
target_link_libraries(nodelet_pipeline ${catkin_LIBRARIES})

get_filename_component(PDR_LAUNCH_DIR "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # Every launch file loads (arguments, included files, packages and node types exist).
  roslaunch_add_file_check(pipeline.launch)
  roslaunch_add_file_check(pdr.launch)
  roslaunch_add_file_check(split.launch walker:=127.0.0.1)
  roslaunch_add_file_check(demo.launch bag:=walk.bag)
  roslaunch_add_file_check(record.launch bag:=walk.bag)
  roslaunch_add_file_check(replay.launch bag:=walk.bag)
  roslaunch_add_file_check(replay.launch bag:=walk.bag rerun:=true)
  roslaunch_add_file_check(pdr.launch building:=building.yaml)
  roslaunch_add_file_check(pdr.launch barometer:=true)
  roslaunch_add_file_check(pdr.launch barometer:=true map_switch:=keep air_temperature:=15)
  roslaunch_add_file_check(replay.launch bag:=walk.bag rerun:=true barometer:=true
    map_switch:=keep air_temperature:=15)
  roslaunch_add_file_check(replay.launch bag:=walk.bag rerun:=true building:=building.yaml)
  # rviz with launch/pdr.rviz under Xvfb (scripts/test.sh starts it and sets DISPLAY): the map
  # and a path are drawn.
  add_rostest_gtest(test_rviz_screenshot test/rviz_screenshot.test test/test_rviz_screenshot.cpp)
  target_include_directories(test_rviz_screenshot PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_rviz_screenshot ${catkin_LIBRARIES})
  target_compile_definitions(test_rviz_screenshot PRIVATE
    PDR_RESULTS_DIR="${CATKIN_TEST_RESULTS_DIR}/pdr_launch"
    PDR_SIMULATE_EXE="${CATKIN_DEVEL_PREFIX}/lib/pdr_sim/pdr_simulate"
    PDR_OFFLINE_EXE="${CATKIN_DEVEL_PREFIX}/lib/pdr_localization/pdr_offline"
    PDR_MAPS_DIR="${PDR_LAUNCH_DIR}/../maps")
  add_dependencies(test_rviz_screenshot rviz_markers)

  # The demo end to end: emulator on a pty -> whole pipeline -> pose against the truth.
  add_rostest_gtest(test_demo_end_to_end test/demo_end_to_end.test test/test_demo_end_to_end.cpp)
  target_include_directories(test_demo_end_to_end PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_demo_end_to_end ${catkin_LIBRARIES})
  add_dependencies(test_demo_end_to_end ${catkin_EXPORTED_TARGETS})
  # Two walkers side by side on one master (namespaces, frame prefixes, two emulators).
  add_rostest(test/two_walkers.test DEPENDENCIES test_demo_end_to_end)
  # The driver and the pipeline advertising distinct addresses (ROS_IP), as on two machines.
  add_rostest(test/split_machines.test)
  add_rostest(test/launch_params.test)
  add_rostest(test/static_transform_params.test DEPENDENCIES static_transform)
  # pipeline.launch with building:= against pdr_offline with the same constants as options and
  # with --building (pdr_localization's test_offline_equals_live, ~building); separate processes,
  # then nodelets in one manager.
  add_rostest(test/offline_equals_live_building.test DEPENDENCIES test_offline_equals_live
    static_transform)
  add_rostest(test/offline_equals_live_building.test ARGS nodelets:=true
    DEPENDENCIES test_offline_equals_live static_transform nodelet_pipeline)
  # pdr_localization's building_file_refused.test loads the nodelets with nodelet_pipeline too.
  if(TARGET test_building_file_refused)
    add_dependencies(test_building_file_refused nodelet_pipeline)
  endif()

  add_rostest_gtest(test_rviz_markers test/rviz_markers.test test/test_rviz_markers.cpp)
  target_include_directories(test_rviz_markers PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_rviz_markers ${catkin_LIBRARIES})
  add_dependencies(test_rviz_markers rviz_markers static_transform ${catkin_EXPORTED_TARGETS})
  target_compile_definitions(test_rviz_markers PRIVATE
    RVIZ_MARKERS_EXE="$<TARGET_FILE:rviz_markers>"
    STATIC_TRANSFORM_EXE="$<TARGET_FILE:static_transform>")

  # With use_sim_time, the clock going back: every node's diagnostics go on.
  add_rostest_gtest(test_diagnostics_time_jump test/diagnostics_time_jump.test
    test/test_diagnostics_time_jump.cpp)
  target_include_directories(test_diagnostics_time_jump PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_diagnostics_time_jump ${catkin_LIBRARIES})
  add_dependencies(test_diagnostics_time_jump ${catkin_EXPORTED_TARGETS})

  # ./pdr report on bags written by the test.
  catkin_add_gtest(test_report test/test_report.cpp src/ros/report_bag_reader.cpp)
  target_include_directories(test_report PRIVATE include ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_report pdr_launch_core ${catkin_LIBRARIES} gtest_main)
  # ... and ./pdr demo-summary on bags it cannot read.
  target_compile_definitions(test_report PRIVATE
    PDR_REPORT_EXE="${CATKIN_DEVEL_PREFIX}/lib/pdr_launch/pdr_report"
    PDR_DEMO_SUMMARY_EXE="${CATKIN_DEVEL_PREFIX}/lib/pdr_launch/pdr_demo_summary")
  add_dependencies(test_report pdr_report pdr_demo_summary)

  # The steps rviz_markers keeps (the bounded walk, restarts when time goes back).
  catkin_add_gtest(test_step_trail test/test_step_trail.cpp)
  target_link_libraries(test_step_trail pdr_launch_core gtest_main)

  # The messages rviz_markers builds from the trail: their layout, what a subscriber from the
  # start and a late one show, the serialized size per step (printed as a figure).
  catkin_add_gtest(test_step_markers test/test_step_markers.cpp src/ros/step_markers.cpp)
  target_include_directories(test_step_markers PRIVATE include ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_step_markers pdr_launch_core ${catkin_LIBRARIES} gtest_main)

  # The shipped maps: the two-floor OctoMap's slices are its floor images.
  catkin_add_gtest(test_shipped_maps test/test_shipped_maps.cpp)
  target_include_directories(test_shipped_maps PRIVATE ${pdr_localization_INCLUDE_DIRS})
  target_link_libraries(test_shipped_maps ${pdr_localization_LIBRARIES} gtest_main)
  target_compile_definitions(test_shipped_maps PRIVATE PDR_MAPS_DIR="${PDR_LAUNCH_DIR}/../maps")

  # The end-to-end test again with one process per component (the file above: one manager).
  add_rostest(test/demo_end_to_end_separate.test DEPENDENCIES test_demo_end_to_end)
  roslaunch_add_file_check(pipeline.launch nodelets:=false)
  roslaunch_add_file_check(demo.launch bag:=walk.bag nodelets:=false)
  # Nodelets and nodes give identical outputs on the same simulated bag.
  add_rostest_gtest(test_nodelet_equivalence test/nodelet_equivalence.test
    test/test_nodelet_equivalence.cpp)
  target_include_directories(test_nodelet_equivalence PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_nodelet_equivalence ${catkin_LIBRARIES})
  add_dependencies(test_nodelet_equivalence ${catkin_EXPORTED_TARGETS})
  target_compile_definitions(test_nodelet_equivalence PRIVATE
    PDR_SIMULATE_EXE="${CATKIN_DEVEL_PREFIX}/lib/pdr_sim/pdr_simulate")

  # The paper's Table 3 in simulation: simulator -> fusion pipeline -> tuned fuzzy base.
  catkin_add_gtest(test_table3 test/test_table3.cpp)
  target_include_directories(test_table3 PRIVATE ${pdr_sim_INCLUDE_DIRS} ${pdr_fusion_INCLUDE_DIRS}
    ${pdr_fuzzy_INCLUDE_DIRS})
  target_link_libraries(test_table3 ${pdr_sim_LIBRARIES} ${pdr_fusion_LIBRARIES}
    ${pdr_fuzzy_LIBRARIES} gtest_main)
  target_compile_definitions(test_table3 PRIVATE
    PDR_DEFAULT_RULE_BASE="${PDR_LAUNCH_DIR}/../pdr_fuzzy/config/default_adult.yaml")
endif()
