tmrrt_add_gtest(test_explore
  SOURCES episode_test.cpp fault_schedule_test.cpp faults_test.cpp kidnap_test.cpp
    mislocalisation_test.cpp
    summary_test.cpp estimated_poses_test.cpp termination_test.cpp
  DEPS tmrrt_explore_lib
  TIMEOUT 900)
