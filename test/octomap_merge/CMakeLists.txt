tmrrt_add_gtest(test_octomap_merge
  SOURCES merge_test.cpp cleanup_test.cpp pose_estimation_test.cpp bnb_search_test.cpp
          ${PROJECT_SOURCE_DIR}/octomap_merge/bench/robot_view.cpp
  DEPS tmrrt_octomap_merge tmrrt_map2d opencv_imgproc
  TIMEOUT 120)
target_include_directories(test_octomap_merge PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                      ${PROJECT_SOURCE_DIR}/octomap_merge/bench
                                                      ${PROJECT_SOURCE_DIR}/octomap_merge/src)
