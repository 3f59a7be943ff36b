tmrrt_add_gtest(test_assigner
  SOURCES
    params_test.cpp
    equations_test.cpp
    filter_test.cpp
    path_cost_test.cpp
    tmrrt_strategy_test.cpp
    rrt_strategy_test.cpp
    greedy_strategy_test.cpp
    coordinated_strategy_test.cpp
    utility_strategy_test.cpp
    termination_test.cpp
    episode_test.cpp
    invalid_lifetimes_test.cpp
    goal_progress_test.cpp
    map_consistency_test.cpp
    localisation_monitor_test.cpp
    solo_explorer_test.cpp
    map_queries_test.cpp
    mappable_termination_test.cpp
  DEPS tmrrt_assigner tmrrt_pipeline
  TIMEOUT 120)
