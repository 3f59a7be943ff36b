tmrrt_add_gtest(test_ompl_frontier
  SOURCES validity_checker_test.cpp motion_classifier_test.cpp frontier_extraction_test.cpp
          rrt_frontier_test.cpp nearest_neighbors_grid2d_test.cpp
  DEPS tmrrt_ompl_frontier tmrrt_map2d TIMEOUT 120)
# Runs build/bin/ompl_frontier_benchmark for a tiny time and parses its log with
# ompl_benchmark_statistics (/usr/bin, package ompl-demos).
tmrrt_add_gtest(test_ompl_frontier_benchmark_log SOURCES benchmark_log_test.cpp DEPS tmrrt_map2d
  TIMEOUT 120)
add_dependencies(test_ompl_frontier_benchmark_log ompl_frontier_benchmark)
