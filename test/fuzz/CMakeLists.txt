# libFuzzer targets for the external inputs (built only with -DTMRRT_FUZZ=ON and clang).
# scripts/fuzz builds them in build-fuzz/ and runs each for a short time on test/fuzz/corpus/.
function(tmrrt_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -g)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endfunction()

tmrrt_add_fuzzer(fuzz_map_file fuzz_map_file.cpp)
target_link_libraries(fuzz_map_file PRIVATE tmrrt_map2d)
tmrrt_add_fuzzer(fuzz_occupancy_grid fuzz_occupancy_grid.cpp)
target_link_libraries(fuzz_occupancy_grid PRIVATE tmrrt_map2d)
if(TARGET tmrrt_pipeline)
  tmrrt_add_fuzzer(fuzz_config fuzz_config.cpp)
  target_link_libraries(fuzz_config PRIVATE tmrrt_pipeline)
endif()
