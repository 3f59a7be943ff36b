tmrrt_add_gtest(test_explore
  SOURCES episode_test.cpp fault_schedule_test.cpp faults_test.cpp kidnap_test.cpp
    mislocalisation_test.cpp
    summary_test.cpp estimated_poses_test.cpp termination_test.cpp baselines_test.cpp
    coordinated_episode_test.cpp
    recorded_episode_test.cpp
  DEPS tmrrt_explore_lib
  TIMEOUT 900
  SANITIZE_FILTER
    "FaultSchedule.*:Summary.*:Episode.OneMinuteOfMapA:Episode.BadMapIsRefusedWithItsName")
tmrrt_add_gtest(test_explore_command_line SOURCES command_line_test.cpp DEPS tmrrt_explore_lib
  TIMEOUT 60)
# Runs the tools in build/bin against bad input.
tmrrt_add_gtest(test_tools_bad_input SOURCES tools_bad_input_test.cpp TIMEOUT 120)
add_dependencies(test_tools_bad_input tmrrt_explore sim_run sim_benchmark map_merge_benchmark
  pipeline_scale_benchmark frontier_demo)
# Runs build/bin/tmrrt_explore in slices and build/bin/tmrrt_merge on them.
tmrrt_add_gtest(test_shards SOURCES shards_test.cpp DEPS tmrrt_explore_lib TIMEOUT 300)
add_dependencies(test_shards tmrrt_explore tmrrt_merge)
