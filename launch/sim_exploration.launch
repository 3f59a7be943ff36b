<!-- Exploration of a simulated map through ROS: tmrrt_sim_node (the simulator of sim/, publishing
     /clock, robot maps, scans, odom, tf, costmaps and move_base action servers) and one nodelet
     manager running the pipeline (tmrrt_exploration/Assigner), optionally RViz.

       roslaunch tmrrt_exploration sim_exploration.launch robots:=3 map:=map_b strategy:=tmrrt \
         speed:=5 rviz:=true result_file:=/tmp/run.json shutdown_on_done:=true
-->
<launch>
  <arg name="robots" default="3"/>
  <arg name="map" default="map_b"/>
  <arg name="strategy" default="tmrrt"/>
  <arg name="config" default="$(find tmrrt_exploration)/config/sim.yaml"/>
  <arg name="speed" default="1.0" doc="k times faster than real time (0: as fast as possible)"/>
  <arg name="rviz" default="false"/>
  <arg name="result_file" default="" doc="write tmrrt_explore's summary.json record here"/>
  <arg name="shutdown_on_done" default="false" doc="end the launch when exploration is done"/>
  <arg name="starts" default="close"/>
  <arg name="seed" default="1"/>
  <arg name="time_limit" default="1800" doc="simulated time cap [s]"/>
  <arg name="manager" default="exploration_manager"/>
  <!-- Run the pipeline only (the simulator elsewhere, e.g. another machine): sim:=false. -->
  <arg name="sim" default="true"/>
  <arg name="pipeline" default="true"/>
  <!-- For another stack (pipeline:=false): the merged map on /map and /map_merge/map, tf map. -->
  <arg name="publish_merged_map" default="false"/>

  <param name="use_sim_time" value="true"/>

  <node if="$(arg sim)" pkg="tmrrt_exploration" type="tmrrt_sim_node" name="tmrrt_sim"
        output="screen" required="$(arg shutdown_on_done)">
    <param name="map" value="$(arg map)"/>
    <param name="maps_dir" value="$(find tmrrt_exploration)/maps"/>
    <param name="robots" value="$(arg robots)"/>
    <param name="starts" value="$(arg starts)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="speed" value="$(arg speed)"/>
    <param name="config" value="$(arg config)"/>
    <param name="time_limit" value="$(arg time_limit)"/>
    <param name="result_file" value="$(arg result_file)"/>
    <param name="shutdown_on_done" value="$(arg shutdown_on_done)"/>
    <param name="strategy" value="$(arg strategy)"/>
    <param name="publish_merged_map" value="$(arg publish_merged_map)"/>
    <param name="merged_map_topic" value="/map,/map_merge/map"/>
  </node>

  <group if="$(arg pipeline)">
    <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
    <include file="$(find tmrrt_exploration)/launch/include/pipeline.launch.xml">
      <arg name="manager" value="$(arg manager)"/>
      <arg name="robots" value="$(arg robots)"/>
      <arg name="strategy" value="$(arg strategy)"/>
      <arg name="config" value="$(arg config)"/>
      <arg name="seed" value="$(arg seed)"/>
    </include>
  </group>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find tmrrt_exploration)/launch/rviz/exploration.rviz"/>
</launch>
