# tmrrt_explore_lib: simulated exploration episodes (sim/ + the pipeline), fault schedules and the
# batch results; the tmrrt_explore tool.
tmrrt_add_library(tmrrt_explore_lib
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES src/episode.cpp src/fault_schedule.cpp src/leftover.cpp src/pipeline_render.cpp
    src/summary.cpp src/command_line.cpp src/shards.cpp
  PUBLIC_DEPS tmrrt_pipeline tmrrt_sim
  PRIVATE_DEPS yaml-cpp ${OpenCV_LIBS})
target_include_directories(tmrrt_explore_lib SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

tmrrt_add_executable(tmrrt_explore SOURCES tools/tmrrt_explore.cpp
  DEPS tmrrt_explore_lib Threads::Threads ${OMPL_LIBRARIES})

tmrrt_add_executable(tmrrt_merge SOURCES tools/tmrrt_merge.cpp DEPS tmrrt_explore_lib)

tmrrt_add_executable(pipeline_scale_benchmark SOURCES bench/pipeline_scale_benchmark.cpp
  DEPS tmrrt_explore_lib ${OMPL_LIBRARIES})
