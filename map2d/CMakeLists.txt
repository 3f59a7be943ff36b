# tmrrt_map2d: the shared 2D map (OcTree of record + raster view) and its file formats.
tmrrt_add_library(tmrrt_map2d
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES src/map2d.cpp src/map_io.cpp
  PUBLIC_DEPS Eigen3::Eigen ${OCTOMAP_LIBRARIES}
  PRIVATE_DEPS ${OpenCV_LIBS} yaml-cpp)
target_include_directories(tmrrt_map2d SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
