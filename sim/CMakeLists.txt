# tmrrt_sim: a headless, deterministic multi-robot simulator implementing the robot interface.
set(TMRRT_SIM_SOURCES
  src/config.cpp
  src/world.cpp
)
tmrrt_add_library(tmrrt_sim
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES ${TMRRT_SIM_SOURCES}
  PUBLIC_DEPS tmrrt_robot_interface tmrrt_map2d yaml-cpp
  PRIVATE_DEPS ${OpenCV_LIBS})
target_include_directories(tmrrt_sim SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

tmrrt_add_executable(make_maps SOURCES tools/make_maps.cpp DEPS tmrrt_map2d)
