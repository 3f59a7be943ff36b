# tmrrt_robot_interface: what an exploration system drives (implemented by sim/ and plugins/).
tmrrt_add_library(tmrrt_robot_interface
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES src/robot_interface.cpp
  PUBLIC_DEPS tmrrt_map2d)

# tmrrt_assigner: the ROS-free decision logic - parameters, frontier filter, assignment strategies
# (tmrrt, rrt, greedy, utility) and termination.
tmrrt_add_library(tmrrt_assigner
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES
    src/params.cpp
    src/map_queries.cpp
    src/mean_shift.cpp
    src/frontier_filter.cpp
    src/path_cost.cpp
    src/frontier_search.cpp
    src/strategy.cpp
    src/tmrrt_equations.cpp
    src/tmrrt_strategy.cpp
    src/rrt_strategy.cpp
    src/greedy_strategy.cpp
    src/utility_strategy.cpp
    src/frontier_targets.cpp
    src/coordinated_strategy.cpp
    src/strategy_registry.cpp
    src/termination.cpp
    src/invalid_lifetimes.cpp
    src/goal_progress.cpp
    src/map_consistency.cpp
    src/localisation_monitor.cpp
  PUBLIC_DEPS tmrrt_robot_interface tmrrt_map2d Eigen3::Eigen
  PRIVATE_DEPS tmrrt_ompl_frontier yaml-cpp ${OMPL_LIBRARIES} ${OpenCV_LIBS})
target_include_directories(tmrrt_assigner SYSTEM PRIVATE
  ${OMPL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# tmrrt_pipeline: the exploration pipeline (merge -> cleanup -> detectors -> filter -> assignment)
# driven through the robot interface, and its combined configuration.
tmrrt_add_library(tmrrt_pipeline
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES src/pipeline_config.cpp src/exploration_system.cpp src/solo_explorer.cpp
  PUBLIC_DEPS tmrrt_assigner tmrrt_octomap_merge tmrrt_ompl_frontier
  PRIVATE_DEPS yaml-cpp)
