# tmrrt_robot_interface: what an exploration system drives (implemented by sim/ and plugins/).
tmrrt_add_library(tmrrt_robot_interface
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES src/robot_interface.cpp
  PUBLIC_DEPS tmrrt_map2d)
