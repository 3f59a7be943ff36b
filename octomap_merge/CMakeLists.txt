# tmrrt_octomap_merge: merging robot maps (known / estimated poses) and the paper's map cleanup.
tmrrt_add_library(tmrrt_octomap_merge
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES src/params.cpp src/warp.cpp src/cleanup.cpp src/pose_estimation.cpp src/acceptance.cpp
          src/map_score.cpp
          src/map_fit.cpp src/map_search.cpp src/bnb_search.cpp
          src/map_merger.cpp
          src/map_merger_estimation.cpp
  PUBLIC_DEPS tmrrt_map2d opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_features2d opencv_calib3d)
target_include_directories(tmrrt_octomap_merge SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

tmrrt_add_executable(map_merge_benchmark
  SOURCES bench/map_merge_benchmark.cpp bench/robot_view.cpp bench/estimate_pairs.cpp
  DEPS tmrrt_octomap_merge opencv_imgproc opencv_imgcodecs)
target_include_directories(map_merge_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bench)
