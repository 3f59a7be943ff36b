<library path="lib/libtmrrt_nodelets">
  <class name="tmrrt_exploration/Assigner" type="tmrrt::plugins::AssignerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      The whole exploration pipeline (assigner::ExplorationSystem: merge, cleanup, global and
      local RRT detectors, frontier filter, the strategy plugin named by ~strategy) driving the
      robots of robot_namelist; publishes map, map_cleaned, tf, detected_points, frontiers,
      invalid_frontiers, current_goals, exploration_markers and exploration_status.
    </description>
  </class>
  <class name="tmrrt_exploration/MapMerge" type="tmrrt::plugins::MapMergeNodelet"
         base_class_type="nodelet::Nodelet">
    <description>octomap_merge::MapMerger on topics: robot maps in, map / map_cleaned and tf
      map -> robot/map out.</description>
  </class>
  <class name="tmrrt_exploration/GlobalDetector" type="tmrrt::plugins::GlobalDetectorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>The global RRT frontier detector (ompl_frontier::RRTFrontier) on map_cleaned;
      publishes detected_points.</description>
  </class>
  <class name="tmrrt_exploration/LocalDetector" type="tmrrt::plugins::LocalDetectorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>A local RRT frontier detector for one robot (~robot), re-rooted at the robot
      after every detection; publishes detected_points.</description>
  </class>
  <class name="tmrrt_exploration/FrontierFilter" type="tmrrt::plugins::FrontierFilterNodelet"
         base_class_type="nodelet::Nodelet">
    <description>assigner::FrontierFilter on topics: detected_points and map_cleaned in,
      frontiers out.</description>
  </class>
  <class name="tmrrt_exploration/RobotMonitor" type="tmrrt::plugins::RobotMonitorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Connects to every robot of robot_namelist (maps, tf poses, move_base action servers) and
      publishes their poses and current goals as markers on exploration_markers. Sends no goals.
    </description>
  </class>
</library>
