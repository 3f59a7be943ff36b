# ROS 1 wrappers of the ROS-free cores (only added when catkin and the ROS packages are found).
#
# tmrrt_ros: message conversions, RViz marker helpers, the parameter reader (XmlRpc -> YAML) and
# RosRobotInterface (tmrrt::assigner::RobotInterface over topics, tf2 and actionlib).
# Shared libraries land in ${CATKIN_DEVEL_PREFIX}/lib, where pluginlib and the linker find them.
tmrrt_add_library(tmrrt_ros
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES src/conversions.cpp src/markers.cpp src/param_reader.cpp src/ros_robot_interface.cpp
  PUBLIC_DEPS tmrrt_map2d tmrrt_robot_interface ${catkin_LIBRARIES} yaml-cpp)
target_include_directories(tmrrt_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})

# devel/setup.bash (and the env.sh that ctest runs rostests under) puts /usr/share on
# ROS_PACKAGE_PATH, where Debian installs nodelet & co.
catkin_add_env_hooks(99.tmrrt_usr_share SHELLS sh DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/env-hooks)

# tmrrt_nodelets: the nodelets (exported in nodelet_plugins.xml through package.xml).
tmrrt_add_library(tmrrt_nodelets
  SOURCES src/nodelets/robot_monitor.cpp
  PUBLIC_DEPS tmrrt_ros)
