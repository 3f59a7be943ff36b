# The install space on its own: launch files, maps, configs, nodes and plugins resolve from it, and
# another catkin package builds a strategy plugin against it that the launch file then runs.
add_test(NAME install_space
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh --build-dir ${CMAKE_BINARY_DIR} --timeout 400)
set_tests_properties(install_space PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE
                                              SKIP_REGULAR_EXPRESSION "SKIPPED")
