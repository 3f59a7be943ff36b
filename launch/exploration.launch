<!-- The exploration pipeline for real robots: one nodelet manager with tmrrt_exploration/Assigner.
     Each robot runs its own driver, mapper (/<robot>/map in <robot>/map), localisation (tf
     <robot>/map -> <robot>/base_link) and move_base (/<robot>/move_base); known start poses go in
     /<robot>/map_merge/init_pose_{x,y,yaw}. See doc/ros.md.

       roslaunch tmrrt_exploration exploration.launch robot_namelist:=robot_1,robot_2,robot_3
-->
<launch>
  <arg name="robot_namelist" default="robot_1,robot_2,robot_3"/>
  <arg name="config" default="$(find tmrrt_exploration)/config/real.yaml"/>
  <arg name="strategy" default="tmrrt"/>
  <arg name="manager" default="exploration_manager"/>
  <arg name="rviz" default="false"/>

  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="assigner" output="screen"
        args="load tmrrt_exploration/Assigner $(arg manager)">
    <rosparam command="load" file="$(arg config)"/>
    <param name="strategy" value="$(arg strategy)"/>
    <param name="robot_namelist" value="$(arg robot_namelist)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find tmrrt_exploration)/launch/rviz/exploration.rviz"/>
</launch>
