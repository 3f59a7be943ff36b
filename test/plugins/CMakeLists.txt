# Tests of plugins/ (only added when ROS is found).
#
# Plain gtests need no ROS master. The rostests start their own master each (rostest picks a free
# port, so `ctest -j` runs them in parallel) and are registered with ctest by catkin's add_rostest,
# whose ctest command returns non-zero when a test fails. Test nodes land in
# ${CATKIN_DEVEL_PREFIX}/lib/tmrrt_exploration where rostest/roslaunch look for them.
tmrrt_add_gtest(test_ros_conversions
  SOURCES conversions_test.cpp markers_test.cpp param_reader_test.cpp
  DEPS tmrrt_ros TIMEOUT 60)

# The simulator node's parts: costmap_2d's values, the anchors' parameter names.
tmrrt_add_gtest(test_sim_ros
  SOURCES costmap_grid_test.cpp anchor_aliases_test.cpp
  DEPS tmrrt_sim_ros TIMEOUT 60)

set(TMRRT_ROS_NODE_DIR ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME})

# tmrrt_ros_test_node(<name> SOURCES ... [GTEST]): a node for the rostests (built with `all`).
function(tmrrt_ros_test_node name)
  cmake_parse_arguments(ARG "GTEST" "" "SOURCES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE tmrrt_ros ${catkin_LIBRARIES} Threads::Threads)
  if(ARG_GTEST)
    target_link_libraries(${name} PRIVATE GTest::gtest)
  endif()
  target_compile_definitions(${name} PRIVATE TMRRT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  tmrrt_target_settings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${TMRRT_ROS_NODE_DIR})
endfunction()

tmrrt_ros_test_node(tmrrt_fake_move_base SOURCES fake_move_base.cpp)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # tmrrt_add_rostest(<file.test> TIMEOUT <s> DEPENDS <targets>): one rostest, run by ctest.
  function(tmrrt_add_rostest file)
    cmake_parse_arguments(ARG "" "TIMEOUT" "DEPENDS" ${ARGN})
    add_rostest(${file} DEPENDENCIES ${ARG_DEPENDS})
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${file})
    string(REPLACE "/" "_" rel ${rel})
    set_tests_properties(_ctest_${PROJECT_NAME}_rostest_${rel} PROPERTIES TIMEOUT ${ARG_TIMEOUT})
  endfunction()

  tmrrt_ros_test_node(test_ros_robot_interface GTEST SOURCES ros_robot_interface_rostest.cpp)
  tmrrt_add_rostest(ros_robot_interface.test TIMEOUT 90
    DEPENDS test_ros_robot_interface tmrrt_fake_move_base)
  tmrrt_ros_test_node(test_ros_params GTEST SOURCES param_reader_rostest.cpp)
  tmrrt_add_rostest(ros_params.test TIMEOUT 60 DEPENDS test_ros_params)
  tmrrt_ros_test_node(test_robot_monitor GTEST SOURCES robot_monitor_rostest.cpp)
  tmrrt_add_rostest(robot_monitor.test TIMEOUT 60
    DEPENDS test_robot_monitor tmrrt_nodelets tmrrt_fake_move_base)

  # The pipeline nodelets in one manager; the strategy plugins by name.
  tmrrt_ros_test_node(test_nodelets_load GTEST SOURCES nodelets_load_rostest.cpp)
  tmrrt_add_rostest(nodelets_load.test TIMEOUT 90
    DEPENDS test_nodelets_load tmrrt_nodelets tmrrt_strategy_plugins)
  # Parameters: refusal with the name (non-zero exit), unknown ones warned about.
  tmrrt_ros_test_node(test_pipeline_params GTEST SOURCES pipeline_params_rostest.cpp)
  target_compile_definitions(test_pipeline_params PRIVATE TMRRT_NODE_DIR="${TMRRT_ROS_NODE_DIR}")
  tmrrt_add_rostest(pipeline_params.test TIMEOUT 120
    DEPENDS test_pipeline_params tmrrt_assigner_node tmrrt_nodelets tmrrt_strategy_plugins)
  # tmrrt_sim_node + the pipeline: a full map_a exploration, a missing move_base, and
  # pipeline/merge_rate observable in the /map rate.
  tmrrt_ros_test_node(test_sim_exploration GTEST SOURCES sim_exploration_rostest.cpp)
  set(sim_deps test_sim_exploration tmrrt_sim_node tmrrt_nodelets tmrrt_strategy_plugins)
  tmrrt_add_rostest(sim_exploration_map_a.test TIMEOUT 320 DEPENDS ${sim_deps})
  tmrrt_add_rostest(sim_exploration_estimate.test TIMEOUT 320 DEPENDS ${sim_deps})
  tmrrt_add_rostest(missing_move_base.test TIMEOUT 180 DEPENDS ${sim_deps})
  tmrrt_add_rostest(bad_map.test TIMEOUT 180 DEPENDS ${sim_deps})
  tmrrt_add_rostest(map_rate.test TIMEOUT 120 DEPENDS ${sim_deps})
  # The simulator as move_base + SLAM for any client: make_plan, goal frames, costmap values.
  tmrrt_ros_test_node(test_sim_services GTEST SOURCES sim_services_rostest.cpp)
  tmrrt_add_rostest(sim_services.test TIMEOUT 150 DEPENDS test_sim_services tmrrt_sim_node)
  # A stack written to the anchors' interfaces (Python, make_plan, goals in `map`), judged by the
  # simulator to 99 %.
  tmrrt_add_rostest(external_stack_map_a.test TIMEOUT 340 DEPENDS ${sim_deps})
endif()

# ROS traffic between two network namespaces over a veth pair (prints SKIPPED, counted as skipped,
# without root or netns support).
add_test(NAME ros_netns_traffic
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns_test.sh --build-dir ${CMAKE_BINARY_DIR} --timeout 60)
set_tests_properties(ros_netns_traffic PROPERTIES TIMEOUT 90 SKIP_REGULAR_EXPRESSION "SKIPPED")
# The simulator node in one namespace, the pipeline in the other: the exploration's ROS traffic
# (maps, tf, move_base actions, clock) crosses the veth pair.
set(tmrrt_netns_server "roslaunch tmrrt_exploration sim_exploration.launch pipeline:=false")
string(APPEND tmrrt_netns_server " robots:=2 map:=map_a speed:=4")
add_test(NAME ros_netns_exploration
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns_test.sh --build-dir ${CMAKE_BINARY_DIR} --timeout 200
          --server-cmd "${tmrrt_netns_server}"
          --client-cmd "${CMAKE_CURRENT_SOURCE_DIR}/netns_pipeline_client.sh")
set_tests_properties(ros_netns_exploration PROPERTIES TIMEOUT 240 SKIP_REGULAR_EXPRESSION "SKIPPED")

# RViz renders under Xvfb and the screenshot's 3D view is not blank.
add_test(NAME ros_rviz_screenshot
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/rviz_screenshot
          --out ${CMAKE_CURRENT_BINARY_DIR}/rviz_screenshot_test.png --wait 6)
set_tests_properties(ros_rviz_screenshot PROPERTIES TIMEOUT 60)
