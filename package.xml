<?xml version="1.0"?>
<package format="2">
  <name>tmrrt_exploration</name>
  <version>0.1.0</version>
  <description>
    Multi-robot exploration with Temporal Memory-based RRT (TM-RRT, Lau et al., IEEE RA-L 2022):
    RRT frontier detection as an OMPL planner, OctoMap/OpenCV map merging with morphological
    cleanup, the TM-RRT goal assigner and its baselines, ROS 1 nodelets and a headless simulator.
  </description>
  <maintainer email="maintainers@tmrrt-exploration.org">tmrrt_exploration maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>move_base_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>std_srvs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_msgs</depend>
  <depend>octomap</depend>
  <depend>ompl</depend>
  <depend>libopencv-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>eigen</depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>

  <export>
    <nodelet plugin="${prefix}/plugins/nodelet_plugins.xml"/>
    <!-- Strategy plugins of tmrrt::assigner::AssignmentStrategy (this package owns the base class);
         another package adds a strategy with <tmrrt_exploration plugin="..."/> -->
    <tmrrt_exploration plugin="${prefix}/plugins/strategy_plugins.xml"/>
  </export>
</package>
