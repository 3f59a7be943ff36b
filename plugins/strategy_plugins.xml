<library path="lib/libtmrrt_strategy_plugins">
  <class name="tmrrt_exploration/tmrrt" type="tmrrt::assigner::TmrrtStrategy"
         base_class_type="tmrrt::assigner::AssignmentStrategy">
    <description>TM-RRT (Lau et al., RA-L 2022): utility with relative-position term, hysteresis,
      adaptive goal durations and the temporal memory of goals.</description>
  </class>
  <class name="tmrrt_exploration/rrt" type="tmrrt::assigner::RrtStrategy"
         base_class_type="tmrrt::assigner::AssignmentStrategy">
    <description>rrt_exploration's assigner (Umari and Mukhopadhyay, IROS 2017).</description>
  </class>
  <class name="tmrrt_exploration/greedy" type="tmrrt::assigner::GreedyStrategy"
         base_class_type="tmrrt::assigner::AssignmentStrategy">
    <description>explore_lite (Hoerner) run independently on every robot.</description>
  </class>
  <class name="tmrrt_exploration/utility" type="tmrrt::assigner::UtilityStrategy"
         base_class_type="tmrrt::assigner::AssignmentStrategy">
    <description>Coordinated utility-based assignment (Burgard et al., T-RO 2005).</description>
  </class>
  <class name="tmrrt_exploration/coordinated" type="tmrrt::assigner::CoordinatedStrategy"
         base_class_type="tmrrt::assigner::AssignmentStrategy">
    <description>The project's coordinated strategy: every robot decided together on path costs,
      for the frontier segments of the merged map and the area a LiDAR would see there, goals kept
      until they pay.</description>
  </class>
</library>
