<!-- N episodes of any exploration stack, judged by tmrrt_sim_node, with one summary: each
     episode runs launch/include/external_episode.launch.xml (the simulator, seed first_seed + k,
     plus the launch file `stack`) to 99 % coverage + settle, the stack's done topic or the time
     limit; OUT/run_<seed>.json are the episodes' records, OUT/summary.json (tmrrt_explore's
     format, every run) and OUT/coverage.csv the batch's.

       roslaunch tmrrt_exploration benchmark_external.launch episodes:=5 map:=map_a \
         stack:=/path/to/my_exploration.launch out:=/tmp/bench
-->
<launch>
  <arg name="stack" doc="the exploration stack: a launch file, started once per episode"/>
  <arg name="episodes" default="3"/>
  <arg name="first_seed" default="1"/>
  <arg name="out" default="/tmp/tmrrt_benchmark_external"/>
  <arg name="map" default="map_a"/>
  <arg name="robots" default="3"/>
  <arg name="starts" default="close"/>
  <arg name="speed" default="4" doc="k times faster than real time"/>
  <arg name="time_limit" default="600" doc="simulated time cap per episode [s]"/>
  <arg name="settle" default="2" doc="[s] simulated after 99 % coverage"/>
  <arg name="config" default="$(find tmrrt_exploration)/config/sim.yaml"/>
  <arg name="done_topic" default="/exploration_done"/>
  <arg name="strategy" default="external" doc="the stack's name in the summary"/>

  <node pkg="tmrrt_exploration" type="tmrrt_benchmark_external" name="benchmark_external"
        output="screen" required="true">
    <param name="stack" value="$(arg stack)"/>
    <param name="episodes" value="$(arg episodes)"/>
    <param name="first_seed" value="$(arg first_seed)"/>
    <param name="out" value="$(arg out)"/>
    <param name="map" value="$(arg map)"/>
    <param name="robots" value="$(arg robots)"/>
    <param name="starts" value="$(arg starts)"/>
    <param name="speed" value="$(arg speed)"/>
    <param name="time_limit" value="$(arg time_limit)"/>
    <param name="settle" value="$(arg settle)"/>
    <param name="config" value="$(arg config)"/>
    <param name="done_topic" value="$(arg done_topic)"/>
    <param name="strategy" value="$(arg strategy)"/>
  </node>
</launch>
