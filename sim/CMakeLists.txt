# tmrrt_sim: a headless, deterministic multi-robot simulator implementing the robot interface.
tmrrt_add_library(tmrrt_sim
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES
    src/config.cpp
    src/world.cpp
    src/kinematics.cpp
    src/lidar.cpp
    src/occupancy_mapper.cpp
    src/costmap.cpp
    src/grid_planner.cpp
    src/navigator.cpp
    src/robot.cpp
    src/observability.cpp
    src/coverage.cpp
    src/metrics.cpp
    src/render.cpp
    src/simulation.cpp
    src/sim_interface.cpp
    src/frontier_explorer.cpp
    src/path_query.cpp
    src/scenario.cpp
    src/layout_plan.cpp
    src/layout_generator.cpp
  PUBLIC_DEPS tmrrt_robot_interface tmrrt_map2d yaml-cpp
  PRIVATE_DEPS ${OpenCV_LIBS})
target_include_directories(tmrrt_sim SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

tmrrt_add_executable(make_maps SOURCES tools/make_maps.cpp DEPS tmrrt_sim)
foreach(tool sim_benchmark sim_run observability_benchmark)
  tmrrt_add_executable(${tool} SOURCES tools/${tool}.cpp DEPS tmrrt_sim)
  target_compile_definitions(${tool} PRIVATE TMRRT_BINARY_DIR="${PROJECT_BINARY_DIR}")
endforeach()
