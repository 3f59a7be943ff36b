<!-- The Assigner nodelet (the whole pipeline) in a running nodelet manager, for robots
     robot_1 .. robot_<robots> (up to 10; more: set robot_namelist yourself). -->
<launch>
  <arg name="manager"/>
  <arg name="robots" default="3"/>
  <arg name="strategy" default="tmrrt"/>
  <arg name="config" default="$(find tmrrt_exploration)/config/sim.yaml"/>
  <arg name="seed" default="1"/>
  <arg name="names" value="$(eval ','.join('robot_%d' % (k + 1) for k in range(int(arg('robots')))))"/>

  <node pkg="nodelet" type="nodelet" name="assigner" output="screen"
        args="load tmrrt_exploration/Assigner $(arg manager)">
    <rosparam command="load" file="$(arg config)"/>
    <param name="strategy" value="$(arg strategy)"/>
    <param name="robot_namelist" value="$(arg names)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
</launch>
