tmrrt_add_gtest(test_sim_core
  SOURCES config_test.cpp kinematics_test.cpp lidar_mapping_test.cpp observability_test.cpp
  DEPS tmrrt_sim TIMEOUT 60)
tmrrt_add_gtest(test_sim_navigation
  SOURCES navigator_test.cpp obstacle_layer_test.cpp simulation_test.cpp fault_test.cpp
    grid_planner_test.cpp path_query_test.cpp
  DEPS tmrrt_sim TIMEOUT 120)
tmrrt_add_gtest(test_sim_layout SOURCES layout_generator_test.cpp DEPS tmrrt_sim TIMEOUT 60)
add_dependencies(test_sim_layout make_maps)  # the command-line test runs it
