<!-- The project's pipeline alone (a nodelet manager and the Assigner nodelet), as a stack for
     benchmark_external.launch:
       roslaunch tmrrt_exploration benchmark_external.launch \
         stack:=$(rospack find tmrrt_exploration)/launch/pipeline_stack.launch -->
<launch>
  <arg name="robots" default="3"/>
  <arg name="strategy" default="tmrrt"/>
  <arg name="config" default="$(find tmrrt_exploration)/config/sim.yaml"/>
  <node pkg="nodelet" type="nodelet" name="exploration_manager" args="manager" output="screen"/>
  <include file="$(find tmrrt_exploration)/launch/include/pipeline.launch.xml">
    <arg name="manager" value="exploration_manager"/>
    <arg name="robots" value="$(arg robots)"/>
    <arg name="strategy" value="$(arg strategy)"/>
    <arg name="config" value="$(arg config)"/>
  </include>
</launch>
