cmake_minimum_required(VERSION 3.10)
project(pdr_localization)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Wpedantic)

# rosbag, roslib, sensor_msgs, tf2_msgs and the other pdr packages: the offline runner (it chains
# the other packages' cores and reads and writes bags).
find_package(catkin REQUIRED COMPONENTS roscpp std_msgs std_srvs geometry_msgs nav_msgs tf2
  tf2_ros diagnostic_updater diagnostic_msgs pdr_msgs rosbag roslib sensor_msgs tf2_msgs
  pdr_fusion pdr_fuzzy pdr_driver nodelet pluginlib)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(octomap REQUIRED)
find_package(PNG REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES pdr_localization_core pdr_localization_io pdr_localization_ros pdr_localization_offline
  CATKIN_DEPENDS roscpp std_msgs std_srvs geometry_msgs nav_msgs tf2 tf2_ros diagnostic_updater
    diagnostic_msgs pdr_msgs pdr_fusion pdr_fuzzy
  DEPENDS EIGEN3)

# ROS-free core: std + Eigen only.
add_library(pdr_localization_core
  src/core/occupancy_grid.cpp
  src/core/map_image.cpp
  src/core/wall_map.cpp
  src/core/motion_model.cpp
  src/core/particle_filter.cpp
  src/core/dead_reckoning.cpp
  src/core/trace_evaluation.cpp
  src/core/waypoint_scoring.cpp
  src/core/run_pooling.cpp
  src/core/smoothed_track.cpp
  src/core/building_constants.cpp
  src/core/climb_detector.cpp
  src/core/floor_tracker.cpp
  src/core/map_switch.cpp)
# pdr_fusion: its sinCos (sin_cos.h, header only) for every particle's move.
target_include_directories(pdr_localization_core PUBLIC include ${pdr_fusion_INCLUDE_DIRS})
target_link_libraries(pdr_localization_core PUBLIC Eigen3::Eigen)

# ROS-free file I/O: map_server YAML (yaml-cpp), PNG (libpng), PGM, OctoMap, CSV.
add_library(pdr_localization_io
  src/io/image_io.cpp
  src/io/map_yaml.cpp
  src/io/octomap_io.cpp
  src/io/csv_io.cpp
  src/io/trajectory_plot.cpp)
# pdr_driver_core: the number syntax of the text readers (pdr_driver/decimal_number.h).
target_include_directories(pdr_localization_io PUBLIC include
  PRIVATE ${OCTOMAP_INCLUDE_DIRS} ${pdr_driver_INCLUDE_DIRS})
# building.yaml: pdr_fusion's reader (io/building_yaml.h names it here).
target_link_libraries(pdr_localization_io PUBLIC pdr_localization_core ${pdr_fusion_LIBRARIES}
  PRIVATE yaml-cpp PNG::PNG ${OCTOMAP_LIBRARIES} ${pdr_driver_LIBRARIES})

# Thin ROS layer.
add_library(pdr_localization_ros
  src/ros/conversions.cpp
  src/ros/map_loader_ros.cpp
  src/ros/dead_reckoning_ros.cpp
  src/ros/particle_filter_ros.cpp
  src/ros/step_refusals.cpp
  src/ros/smoothed_path_ros.cpp
  src/ros/floor_tracker_ros.cpp)
target_include_directories(pdr_localization_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(pdr_localization_ros PUBLIC pdr_localization_io pdr_localization_core
  ${catkin_LIBRARIES})
add_dependencies(pdr_localization_ros ${catkin_EXPORTED_TARGETS})

add_executable(map_loader src/map_loader_node.cpp)
target_link_libraries(map_loader pdr_localization_ros)
add_executable(dead_reckoning src/dead_reckoning_node.cpp)
target_link_libraries(dead_reckoning pdr_localization_ros)
add_executable(particle_filter src/particle_filter_node.cpp)
target_link_libraries(particle_filter pdr_localization_ros)
add_executable(floor_tracker src/floor_tracker_node.cpp)
target_link_libraries(floor_tracker pdr_localization_ros)

# map_loader, dead_reckoning and particle_filter as nodelets (nodelet_plugins.xml).
add_library(pdr_localization_nodelets src/ros/localization_nodelets.cpp)
# pluginlib's headers include boost/bind.hpp, which warns unless told where the placeholders live.
target_compile_definitions(pdr_localization_nodelets PRIVATE BOOST_BIND_GLOBAL_PLACEHOLDERS)
target_link_libraries(pdr_localization_nodelets pdr_localization_ros)
install(TARGETS pdr_localization_nodelets LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# The offline runner's processing: the nodes' cores chained as their topics chain them (ROS-free;
# the one library of this package that links the other packages' cores).
add_library(pdr_localization_offline src/offline/offline_runner.cpp
  src/offline/survey_pipeline.cpp)
target_include_directories(pdr_localization_offline PUBLIC include ${pdr_fusion_INCLUDE_DIRS}
  ${pdr_fuzzy_INCLUDE_DIRS})
target_link_libraries(pdr_localization_offline PUBLIC pdr_localization_core ${pdr_fusion_LIBRARIES}
  ${pdr_fuzzy_LIBRARIES})

# Command-line tools.
get_filename_component(PDR_PKG_REAL "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
add_executable(pdr_offline src/tools/pdr_offline.cpp src/tools/offline_options.cpp
  src/tools/recording_input.cpp src/tools/run_outputs.cpp src/tools/run_scores.cpp)
target_include_directories(pdr_offline PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(pdr_offline pdr_localization_offline pdr_localization_ros
  ${pdr_driver_LIBRARIES} ${catkin_LIBRARIES})
target_compile_definitions(pdr_offline PRIVATE
  PDR_FUZZY_DEFAULT_BASE="${PDR_PKG_REAL}/../pdr_fuzzy/config/default_adult.yaml")
add_dependencies(pdr_offline ${catkin_EXPORTED_TARGETS})
add_executable(pdr_make_map src/tools/pdr_make_map.cpp)
target_link_libraries(pdr_make_map pdr_localization_io)
add_executable(pdr_localize_trace src/tools/pdr_localize_trace.cpp)
target_link_libraries(pdr_localize_trace pdr_localization_io)
add_executable(pdr_fit_building src/tools/pdr_fit_building.cpp)
target_link_libraries(pdr_fit_building pdr_localization_offline pdr_localization_io)
add_executable(pdr_score_runs src/tools/pdr_score_runs.cpp)
target_link_libraries(pdr_score_runs pdr_localization_io)
# The command-line tools read their arguments with pdr_driver::CommandLine.
foreach(tool pdr_make_map pdr_localize_trace pdr_fit_building pdr_score_runs)
  target_include_directories(${tool} PRIVATE ${pdr_driver_INCLUDE_DIRS})
  target_link_libraries(${tool} ${pdr_driver_LIBRARIES})
endforeach()

install(TARGETS pdr_localization_core pdr_localization_io pdr_localization_ros
  pdr_localization_offline map_loader dead_reckoning particle_filter floor_tracker pdr_make_map pdr_localize_trace
  pdr_offline pdr_fit_building pdr_score_runs
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# Real recordings: ../shared/datasets from the repository root (the package dir is reached through
# a symlink in .ws/src, hence REALPATH).
get_filename_component(PDR_DATASETS_DIR "${PDR_PKG_REAL}/../../shared/datasets" ABSOLUTE)
# A git worktree may sit deeper than the main checkout: the nearest ancestor holding
# shared/datasets wins (tests skip when there is none).
set(_dir "${PDR_PKG_REAL}/..")
foreach(_up RANGE 3)
  get_filename_component(_dir "${_dir}/.." ABSOLUTE)
  if(EXISTS "${_dir}/shared/datasets")
    set(PDR_DATASETS_DIR "${_dir}/shared/datasets")
    break()
  endif()
endforeach()

if(CATKIN_ENABLE_TESTING)
  foreach(t map_loading grid_traversal wall_map particle_filter dead_reckoning octomap_io
      real_floor_plan trace_evaluation normal_sampler smoothed_track building_constants
      building_yaml floor_tracker climb_detector trajectory_plot map_switch waypoint_scoring)
    catkin_add_gtest(test_${t} test/test_${t}.cpp)
    target_link_libraries(test_${t} pdr_localization_io pdr_localization_core PNG::PNG gtest_main)
    target_compile_definitions(test_${t} PRIVATE PDR_DATASETS_DIR="${PDR_DATASETS_DIR}"
      PDR_MAKE_MAP_EXE="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/pdr_make_map"
      PDR_LOCALIZE_TRACE_EXE="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/pdr_localize_trace")
  endforeach()
  add_dependencies(test_octomap_io pdr_make_map)
  # It writes an octree of its own (a tree too large to slice).
  target_include_directories(test_octomap_io PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(test_octomap_io ${OCTOMAP_LIBRARIES})
  add_dependencies(test_trace_evaluation pdr_localize_trace)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch/localization.launch IGNORE_UNSET_ARGS)
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_particle_filter_node test/particle_filter_node.test
    test/test_particle_filter_node.cpp)
  target_link_libraries(test_particle_filter_node ${catkin_LIBRARIES})
  target_include_directories(test_particle_filter_node PRIVATE ${catkin_INCLUDE_DIRS})
  target_compile_definitions(test_particle_filter_node PRIVATE
    PDR_PARTICLE_FILTER_EXE="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/particle_filter"
    PDR_DEAD_RECKONING_EXE="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/dead_reckoning"
    PDR_MAP_LOADER_EXE="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/map_loader"
    PDR_TEST_DATA_DIR="${PDR_PKG_REAL}/test/data")
  add_dependencies(test_particle_filter_node particle_filter map_loader dead_reckoning
    ${catkin_EXPORTED_TARGETS})
  add_rostest(test/particle_filter_node_unknown_heading.test DEPENDENCIES test_particle_filter_node)
  add_rostest(test/particle_filter_time_jump.test DEPENDENCIES test_particle_filter_node)
  # use_sim_time: re-estimates after a 12 s stand reach tf at once; then the clock goes back.
  add_rostest(test/particle_filter_long_stand.test DEPENDENCIES test_particle_filter_node)
  # map_loader's diagnostics (the map it publishes, a failed floor switch).
  add_rostest_gtest(test_map_loader_diagnostics test/map_loader_diagnostics.test
    test/test_map_loader_diagnostics.cpp)
  target_link_libraries(test_map_loader_diagnostics ${catkin_LIBRARIES})
  target_include_directories(test_map_loader_diagnostics PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(test_map_loader_diagnostics map_loader ${catkin_EXPORTED_TARGETS})
  # floor_tracker: a simulated climb switches `floor` and map_loader's map.
  add_rostest_gtest(test_floor_tracker_node test/floor_tracker_node.test
    test/test_floor_tracker_node.cpp)
  target_link_libraries(test_floor_tracker_node pdr_localization_ros ${catkin_LIBRARIES})
  target_include_directories(test_floor_tracker_node PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(test_floor_tracker_node floor_tracker map_loader ${catkin_EXPORTED_TARGETS})
  # tf map -> base_link at each pose's stamp is the pose (the timer on, steps stamped in the past).
  add_rostest_gtest(test_particle_filter_tf test/particle_filter_tf.test
    test/test_particle_filter_tf.cpp)
  target_link_libraries(test_particle_filter_tf ${catkin_LIBRARIES})
  target_include_directories(test_particle_filter_tf PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(test_particle_filter_tf particle_filter map_loader dead_reckoning
    ${catkin_EXPORTED_TARGETS})

  # The offline runner: the tool on CSV and bag walks (moved from pdr_fusion).
  catkin_add_gtest(test_pdr_offline test/test_pdr_offline.cpp)
  target_include_directories(test_pdr_offline PRIVATE ${catkin_INCLUDE_DIRS}
    ${pdr_driver_INCLUDE_DIRS})
  target_link_libraries(test_pdr_offline pdr_localization_io ${pdr_fusion_LIBRARIES}
    ${pdr_driver_LIBRARIES} ${catkin_LIBRARIES} gtest_main)
  target_compile_definitions(test_pdr_offline PRIVATE
    PDR_OFFLINE_EXE="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/pdr_offline"
    PDR_LOCALIZATION_TEST_DIR="${PDR_PKG_REAL}/test" PDR_MAPS_DIR="${PDR_PKG_REAL}/../maps")
  add_dependencies(test_pdr_offline pdr_offline)

  # pdr_offline scored at surveyed waypoints, beside pdr_localize_trace and pdr_import's
  # --waypoints-out (the tools as processes; a site-1 trace when the dataset is there).
  catkin_add_gtest(test_offline_scoring test/test_offline_scoring.cpp)
  target_include_directories(test_offline_scoring PRIVATE ${pdr_fusion_INCLUDE_DIRS})
  target_link_libraries(test_offline_scoring ${pdr_fusion_LIBRARIES} Eigen3::Eigen gtest_main)
  target_compile_definitions(test_offline_scoring PRIVATE PDR_DATASETS_DIR="${PDR_DATASETS_DIR}"
    PDR_OFFLINE_EXE="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/pdr_offline"
    PDR_LOCALIZE_TRACE_EXE="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/pdr_localize_trace"
    PDR_SCORE_RUNS_EXE="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/pdr_score_runs"
    PDR_IMPORT_EXE="${CATKIN_DEVEL_PREFIX}/lib/pdr_driver/pdr_import")
  add_dependencies(test_offline_scoring pdr_offline pdr_localize_trace pdr_score_runs)
  if(TARGET pdr_import)
    add_dependencies(test_offline_scoring pdr_import)
  endif()
  # ./pdr score-runs on hand-written errors.csv files (the tool as a process).
  catkin_add_gtest(test_score_runs test/test_score_runs.cpp)
  target_link_libraries(test_score_runs gtest_main)
  target_compile_definitions(test_score_runs PRIVATE
    PDR_SCORE_RUNS_EXE="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/pdr_score_runs")
  add_dependencies(test_score_runs pdr_score_runs)

  # Accuracy of the offline runner's code on the simulated loop (10 seeds).
  find_package(pdr_sim REQUIRED)  # test only; not through catkin's components (keeps catkin_*)
  catkin_add_gtest(test_offline_accuracy test/test_offline_accuracy.cpp)
  target_include_directories(test_offline_accuracy PRIVATE ${pdr_sim_INCLUDE_DIRS})
  target_link_libraries(test_offline_accuracy pdr_localization_offline pdr_localization_io
    ${pdr_sim_LIBRARIES} gtest_main)
  target_compile_definitions(test_offline_accuracy PRIVATE PDR_MAPS_DIR="${PDR_PKG_REAL}/../maps"
    PDR_FUZZY_DEFAULT_BASE="${PDR_PKG_REAL}/../pdr_fuzzy/config/default_adult.yaml")

  # pdr_fit_building end to end on simulated phone walks, pdr_offline --building (and on site 1
  # when the dataset is there).
  catkin_add_gtest(test_fit_building test/test_fit_building.cpp)
  target_include_directories(test_fit_building PRIVATE ${pdr_sim_INCLUDE_DIRS})
  target_link_libraries(test_fit_building pdr_localization_io ${pdr_sim_LIBRARIES} gtest_main)
  target_compile_definitions(test_fit_building PRIVATE PDR_DATASETS_DIR="${PDR_DATASETS_DIR}"
    PDR_FIT_BUILDING_EXE="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/pdr_fit_building"
    PDR_OFFLINE_EXE="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/pdr_offline")
  add_dependencies(test_fit_building pdr_fit_building pdr_offline)

  # offline::fitHardIron on a simulated phone walk with a known magnetometer offset.
  catkin_add_gtest(test_survey_hard_iron test/test_survey_hard_iron.cpp)
  target_include_directories(test_survey_hard_iron PRIVATE ${pdr_sim_INCLUDE_DIRS})
  target_link_libraries(test_survey_hard_iron pdr_localization_offline ${pdr_sim_LIBRARIES}
    gtest_main)

  # The pipeline's running hard-iron estimate on a simulated phone walk with a known offset.
  catkin_add_gtest(test_running_hard_iron_walk test/test_running_hard_iron_walk.cpp)
  target_include_directories(test_running_hard_iron_walk PRIVATE ${pdr_sim_INCLUDE_DIRS})
  target_link_libraries(test_running_hard_iron_walk pdr_localization_offline ${pdr_sim_LIBRARIES}
    gtest_main)

  # Site-1 with our own steps from the handheld traces (skips without the dataset).
  catkin_add_gtest(test_site1_own_steps test/test_site1_own_steps.cpp
    test/site1_configuration.cpp)
  target_link_libraries(test_site1_own_steps pdr_localization_offline pdr_localization_io
    ${pdr_driver_LIBRARIES} gtest_main)
  target_include_directories(test_site1_own_steps PRIVATE ${pdr_driver_INCLUDE_DIRS})
  target_compile_definitions(test_site1_own_steps PRIVATE PDR_DATASETS_DIR="${PDR_DATASETS_DIR}"
    PDR_SITE1_BREAKDOWN_EXE="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/site1_breakdown")
  add_dependencies(test_site1_own_steps site1_breakdown)

  # Developer tool: per-walk breakdown of the handheld dead reckoning on a site-1 style dataset.
  add_executable(site1_breakdown test/site1_breakdown.cpp test/site1_breakdown_options.cpp
    test/site1_field_maps.cpp test/site1_smoothers.cpp test/site1_configuration.cpp)
  target_link_libraries(site1_breakdown pdr_localization_offline pdr_localization_io
    ${pdr_driver_LIBRARIES})
  target_include_directories(site1_breakdown PRIVATE ${pdr_driver_INCLUDE_DIRS})
  target_compile_definitions(site1_breakdown PRIVATE
    PDR_FUZZY_DEFAULT_BASE="${PDR_PKG_REAL}/../pdr_fuzzy/config/default_adult.yaml")
  # Its command line (--help, unknown options) as a process; no dataset needed.
  catkin_add_gtest(test_site1_breakdown_usage test/test_site1_breakdown_usage.cpp)
  target_compile_definitions(test_site1_breakdown_usage PRIVATE
    PDR_SITE1_BREAKDOWN_EXE="$<TARGET_FILE:site1_breakdown>"
    PDR_SITE1_BREAKDOWN_SOURCE="${PDR_PKG_REAL}/test/site1_breakdown.cpp"
    PDR_DATASETS_DIR="${PDR_DATASETS_DIR}")
  target_link_libraries(test_site1_breakdown_usage gtest_main)
  add_dependencies(test_site1_breakdown_usage site1_breakdown)

  # pdr_offline --barometer on the simulated two-floor walk (the tools as processes).
  catkin_add_gtest(test_offline_floors test/test_offline_floors.cpp)
  target_include_directories(test_offline_floors PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_offline_floors ${catkin_LIBRARIES} gtest_main)
  target_compile_definitions(test_offline_floors PRIVATE
    PDR_OFFLINE_EXE="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/pdr_offline"
    PDR_SIMULATE_EXE="${CATKIN_DEVEL_PREFIX}/lib/pdr_sim/pdr_simulate"
    PDR_MAPS_DIR="${PDR_PKG_REAL}/../maps")
  add_dependencies(test_offline_floors pdr_offline pdr_simulate)

  # Offline equals live: the live nodes (rostest) and pdr_offline on one simulated lap.
  add_rostest_gtest(test_offline_equals_live test/offline_equals_live.test
    test/test_offline_equals_live.cpp)
  target_include_directories(test_offline_equals_live PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_offline_equals_live ${catkin_LIBRARIES})
  target_compile_definitions(test_offline_equals_live PRIVATE
    PDR_OFFLINE_EXE="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/pdr_offline"
    PDR_SIMULATE_EXE="${CATKIN_DEVEL_PREFIX}/lib/pdr_sim/pdr_simulate"
    PDR_MAPS_DIR="${PDR_PKG_REAL}/../maps")
  add_dependencies(test_offline_equals_live pdr_offline particle_filter pdr_simulate attitude_node
    step_node step_length_node ${catkin_EXPORTED_TARGETS})
  # ~building_file on the node programs: a contradicting parameter or a bad file stops them.
  add_rostest_gtest(test_building_file_refused test/building_file_refused.test
    test/test_building_file_refused.cpp)
  target_include_directories(test_building_file_refused PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_building_file_refused ${catkin_LIBRARIES})
  target_compile_definitions(test_building_file_refused PRIVATE
    PDR_DEVEL_LIB="${CATKIN_DEVEL_PREFIX}/lib" PDR_TEST_DATA_DIR="${PDR_PKG_REAL}/test/data")
  add_dependencies(test_building_file_refused particle_filter attitude_node step_node
    step_length_node ${catkin_EXPORTED_TARGETS})
  # ~heading/mag_offset_store on the real attitude_node, fed the simulated phone walk.
  add_rostest_gtest(test_mag_offset_store_node test/mag_offset_store_node.test
    test/test_mag_offset_store_node.cpp)
  target_include_directories(test_mag_offset_store_node PRIVATE ${catkin_INCLUDE_DIRS}
    ${pdr_sim_INCLUDE_DIRS})
  target_link_libraries(test_mag_offset_store_node ${pdr_sim_LIBRARIES} ${catkin_LIBRARIES})
  target_compile_definitions(test_mag_offset_store_node PRIVATE
    PDR_DEVEL_LIB="${CATKIN_DEVEL_PREFIX}/lib")
  add_dependencies(test_mag_offset_store_node attitude_node ${catkin_EXPORTED_TARGETS})
  # The same with the particle filter's ~smooth: pdr/smoothed_path against smoothed.csv.
  add_rostest(test/offline_equals_live_smooth.test DEPENDENCIES test_offline_equals_live)
  # With floors: floor_tracker and the two-floor OctoMap against pdr_offline --barometer.
  add_rostest(test/offline_equals_live_barometer.test DEPENDENCIES test_offline_equals_live
    floor_tracker)
  # Both: the smoothed path across the floor change (a redraw) against smoothed.csv.
  add_rostest(test/offline_equals_live_barometer_smooth.test DEPENDENCIES test_offline_equals_live
    floor_tracker)
  add_rostest(test/offline_equals_live_barometer_smooth.test ARGS map_switch:=keep
    DEPENDENCIES test_offline_equals_live floor_tracker)
endif()

option(PDR_BUILD_BENCH "Build the Google Benchmark programs" OFF)
if(PDR_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_particle_filter bench/bench_particle_filter.cpp)
  target_link_libraries(bench_particle_filter pdr_localization_io pdr_localization_core
    benchmark::benchmark)
  target_compile_definitions(bench_particle_filter PRIVATE
    PDR_DATASETS_DIR="${PDR_DATASETS_DIR}")
  find_package(pdr_sim REQUIRED)
  add_executable(bench_offline bench/bench_offline.cpp)
  target_include_directories(bench_offline PRIVATE ${pdr_sim_INCLUDE_DIRS})
  target_link_libraries(bench_offline pdr_localization_offline pdr_localization_io
    ${pdr_sim_LIBRARIES} benchmark::benchmark)
  target_compile_definitions(bench_offline PRIVATE PDR_MAPS_DIR="${PDR_PKG_REAL}/../maps"
    PDR_FUZZY_DEFAULT_BASE="${PDR_PKG_REAL}/../pdr_fuzzy/config/default_adult.yaml")
endif()
