<?xml version="1.0"?>
<package format="2">
  <name>external_strategy</name>
  <version>0.1.0</version>
  <description>A strategy plugin built outside tmrrt_exploration, against its install space.</description>
  <maintainer email="maintainers@tmrrt-exploration.org">tmrrt_exploration maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>tmrrt_exploration</depend>
  <depend>pluginlib</depend>
  <export>
    <tmrrt_exploration plugin="${prefix}/strategy_plugins.xml"/>
  </export>
</package>
