tmrrt_add_gtest(test_map2d
  SOURCES map2d_test.cpp map_io_test.cpp map_io_bad_files_test.cpp cli_test.cpp
  DEPS tmrrt_map2d ${OpenCV_LIBS})
