# ROS 1 wrappers of the ROS-free cores (only added when catkin and the ROS packages are found).
#
# tmrrt_ros: message conversions, RViz marker helpers, the parameter reader (XmlRpc -> YAML) and
# RosRobotInterface (tmrrt::assigner::RobotInterface over topics, tf2 and actionlib).
# Shared libraries land in ${CATKIN_DEVEL_PREFIX}/lib, where pluginlib and the linker find them.
tmrrt_add_library(tmrrt_ros
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES src/conversions.cpp src/markers.cpp src/param_reader.cpp src/ros_robot_interface.cpp
          src/pipeline_params.cpp src/nodelet_status.cpp src/strategy_loader.cpp
          src/anchor_aliases.cpp
  PUBLIC_DEPS tmrrt_map2d tmrrt_robot_interface tmrrt_pipeline ${catkin_LIBRARIES} yaml-cpp)
target_include_directories(tmrrt_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})

# devel/setup.bash (and the env.sh that ctest runs rostests under) puts /usr/share on
# ROS_PACKAGE_PATH, where Debian installs nodelet & co.
catkin_add_env_hooks(99.tmrrt_usr_share SHELLS sh DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/env-hooks)

# tmrrt_nodelets: the nodelets (exported in nodelet_plugins.xml through package.xml).
tmrrt_add_library(tmrrt_nodelets
  SOURCES src/nodelets/robot_monitor.cpp src/nodelets/common.cpp src/nodelets/assigner.cpp
          src/nodelets/map_merge.cpp src/nodelets/rrt_detector.cpp src/nodelets/frontier_filter.cpp
  PUBLIC_DEPS tmrrt_ros tmrrt_pipeline)

# tmrrt_strategy_plugins: the four strategies as pluginlib plugins of
# tmrrt::assigner::AssignmentStrategy (strategy_plugins.xml, exported in package.xml).
tmrrt_add_library(tmrrt_strategy_plugins
  SOURCES src/strategy_plugins.cpp
  PUBLIC_DEPS tmrrt_assigner ${catkin_LIBRARIES})
target_include_directories(tmrrt_strategy_plugins SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})

# ROS nodes land in devel/lib/tmrrt_exploration, where rosrun / roslaunch look for them.
set(TMRRT_NODE_DIR ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME})
# tmrrt_nodelet_node(<exe> <nodelet type> <default node name>): a nodelet as a standalone node.
function(tmrrt_nodelet_node exe type node_name)
  add_executable(${exe} src/nodes/nodelet_node.cpp)
  target_link_libraries(${exe} PRIVATE tmrrt_ros ${catkin_LIBRARIES})
  target_compile_definitions(${exe} PRIVATE TMRRT_NODELET_TYPE="${type}"
                                            TMRRT_NODE_NAME="${node_name}")
  tmrrt_target_settings(${exe})
  set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${TMRRT_NODE_DIR})
  add_dependencies(${exe} tmrrt_nodelets tmrrt_strategy_plugins)
endfunction()
tmrrt_nodelet_node(tmrrt_assigner_node tmrrt_exploration/Assigner tmrrt_assigner)
tmrrt_nodelet_node(tmrrt_map_merge_node tmrrt_exploration/MapMerge tmrrt_map_merge)
tmrrt_nodelet_node(tmrrt_global_detector_node tmrrt_exploration/GlobalDetector global_detector)
tmrrt_nodelet_node(tmrrt_local_detector_node tmrrt_exploration/LocalDetector local_detector)
tmrrt_nodelet_node(tmrrt_frontier_filter_node tmrrt_exploration/FrontierFilter frontier_filter)

# tmrrt_sim_ros: what tmrrt_sim_node offers beyond the simulator's own topics - move_base's plan
# services, goals and plan requests in any tf frame, costmap_2d's published values, the merged map,
# the end of an episode and its result for any exploration stack.
tmrrt_add_library(tmrrt_sim_ros
  SOURCES src/sim/costmap_grid.cpp src/sim/frame_resolver.cpp src/sim/plan_services.cpp
          src/sim/merged_map.cpp src/sim/episode_judge.cpp src/sim/clicked_points.cpp
  PUBLIC_DEPS tmrrt_ros tmrrt_sim tmrrt_octomap_merge tmrrt_explore_lib ${catkin_LIBRARIES})

# tmrrt_sim_node: the simulator of sim/ under ROS (clock, maps, scans, odom, tf, costmaps,
# move_base action servers).
add_executable(tmrrt_sim_node src/nodes/sim_node.cpp)
target_link_libraries(tmrrt_sim_node PRIVATE tmrrt_sim_ros tmrrt_explore_lib tmrrt_sim
                                             ${catkin_LIBRARIES} Threads::Threads)
target_compile_definitions(tmrrt_sim_node PRIVATE TMRRT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  TMRRT_BINARY_DIR="${PROJECT_BINARY_DIR}")
tmrrt_target_settings(tmrrt_sim_node)
set_target_properties(tmrrt_sim_node PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${TMRRT_NODE_DIR})
