# tmrrt_ompl_frontier: RRT frontier detection as an OMPL planner on a Map2D, with validity checkers,
# the exact motion classifier, exhaustive frontier extraction and the partially explored maps.
tmrrt_add_library(tmrrt_ompl_frontier
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES src/validity_checker.cpp src/state_space.cpp src/motion_classifier.cpp
          src/frontier_extraction.cpp src/partial_map.cpp src/frontier_goal.cpp
          src/rrt_frontier.cpp
  PUBLIC_DEPS tmrrt_map2d ${OMPL_LIBRARIES} ${OpenCV_LIBS} Threads::Threads)
target_include_directories(tmrrt_ompl_frontier SYSTEM PUBLIC ${OMPL_INCLUDE_DIR})

tmrrt_add_executable(frontier_demo SOURCES tools/frontier_demo.cpp
  DEPS tmrrt_ompl_frontier tmrrt_map2d ${OpenCV_LIBS})
tmrrt_add_executable(ompl_frontier_benchmark SOURCES tools/ompl_frontier_benchmark.cpp
  DEPS tmrrt_ompl_frontier tmrrt_map2d ${OMPL_LIBRARIES})
