<!-- anchor_style_explorer.py as a stack for benchmark_external.launch (3 robots, goals in /map,
     the merged map from /map_merge/map, done on /exploration_done). -->
<launch>
  <arg name="robots" default="3"/>
  <node pkg="tmrrt_exploration" type="anchor_style_explorer.py" name="explorer" output="screen">
    <param name="n_robots" value="$(arg robots)"/>
    <param name="global_frame" value="/map"/>
    <param name="map_topic" value="/map_merge/map"/>
    <param name="done_topic" value="/exploration_done"/>
  </node>
</launch>
