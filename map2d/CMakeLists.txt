# tmrrt_map2d: the shared 2D map (OcTree of record + raster view) and its file formats, and the
# command-line parser, checked file writes and duplicate-key check (tmrrt/cli/) of every tool.
tmrrt_add_library(tmrrt_map2d
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES src/map2d.cpp src/map_io.cpp src/cli_args.cpp src/cli_output.cpp
    src/cli_yaml_keys.cpp
  PUBLIC_DEPS Eigen3::Eigen ${OCTOMAP_LIBRARIES}
  PRIVATE_DEPS ${OpenCV_LIBS} yaml-cpp)
target_include_directories(tmrrt_map2d SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
