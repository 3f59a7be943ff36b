<library path="lib/libtmrrt_nodelets">
  <class name="tmrrt_exploration/RobotMonitor" type="tmrrt::plugins::RobotMonitorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Connects to every robot of robot_namelist (maps, tf poses, move_base action servers) and
      publishes their poses and current goals as markers on exploration_markers. Sends no goals.
    </description>
  </class>
</library>
