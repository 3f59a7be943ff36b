<!-- One episode of benchmark_external.launch: tmrrt_sim_node as judge (ends at 99 % + settle, at
     done_topic or at the time limit, then exits and so ends this launch) and the stack under
     test, the launch file `stack`. -->
<launch>
  <arg name="stack"/>
  <arg name="seed"/>
  <arg name="result_file"/>
  <arg name="coverage_file"/>
  <arg name="map" default="map_a"/>
  <arg name="robots" default="3"/>
  <arg name="starts" default="close"/>
  <arg name="speed" default="4"/>
  <arg name="time_limit" default="600"/>
  <arg name="settle" default="2"/>
  <arg name="config" default="$(find tmrrt_exploration)/config/sim.yaml"/>
  <arg name="done_topic" default="/exploration_done"/>
  <arg name="strategy" default="external"/>
  <arg name="publish_merged_map" default="true"/>
  <arg name="merged_map_topic" default="/map,/map_merge/map"/>
  <!-- rrt_exploration's detectors wait for five points on /clicked_point: sent by the simulator. -->
  <arg name="publish_clicked_points" default="true"/>

  <param name="use_sim_time" value="true"/>
  <node pkg="tmrrt_exploration" type="tmrrt_sim_node" name="tmrrt_sim" output="screen"
        required="true">
    <param name="map" value="$(arg map)"/>
    <param name="robots" value="$(arg robots)"/>
    <param name="starts" value="$(arg starts)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="speed" value="$(arg speed)"/>
    <param name="config" value="$(arg config)"/>
    <param name="time_limit" value="$(arg time_limit)"/>
    <param name="stop_at_99" value="true"/>
    <param name="settle" value="$(arg settle)"/>
    <param name="done_topic" value="$(arg done_topic)"/>
    <param name="strategy" value="$(arg strategy)"/>
    <param name="publish_merged_map" value="$(arg publish_merged_map)"/>
    <param name="merged_map_topic" value="$(arg merged_map_topic)"/>
    <param name="publish_clicked_points" value="$(arg publish_clicked_points)"/>
    <param name="result_file" value="$(arg result_file)"/>
    <param name="coverage_file" value="$(arg coverage_file)"/>
    <param name="shutdown_on_done" value="true"/>
  </node>
  <include file="$(arg stack)"/>
</launch>
