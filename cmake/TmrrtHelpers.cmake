# Shared build settings of tmrrt_exploration's targets.

# Warnings and sanitizers for our own code; third-party headers come in as SYSTEM includes.
function(tmrrt_target_settings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(TMRRT_SANITIZE)
    # -O1: ASan's recommended level; the checks stay, the tests run several times faster than -O0.
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all
                                             -fno-omit-frame-pointer -O1)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# tmrrt_add_library(<name> SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ... INCLUDE <dir>)
function(tmrrt_add_library name)
  cmake_parse_arguments(ARG "" "INCLUDE" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} SHARED ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${ARG_INCLUDE})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  tmrrt_target_settings(${name})
endfunction()

# tmrrt_add_executable(<name> SOURCES ... DEPS ...): a tool or benchmark in build/bin.
function(tmrrt_add_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_compile_definitions(${name} PRIVATE TMRRT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             TMRRT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  tmrrt_target_settings(${name})
endfunction()

# tmrrt_add_gtest(<name> SOURCES ... DEPS ... [TIMEOUT s] [SANITIZE_FILTER pattern]): a GoogleTest
# binary run by ctest. In a sanitizer build (TMRRT_SANITIZE) only the tests matching
# SANITIZE_FILTER (a --gtest_filter pattern) run, when one is given: whole exploration episodes run
# in the normal build, the sanitizers see the units and one short episode.
# Tests find bundled data through the TMRRT_SOURCE_DIR definition.
function(tmrrt_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT;SANITIZE_FILTER" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main Threads::Threads)
  target_compile_definitions(${name} PRIVATE TMRRT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             TMRRT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  tmrrt_target_settings(${name})
  set(filter "")
  if(TMRRT_SANITIZE AND ARG_SANITIZE_FILTER)
    set(filter "--gtest_filter=${ARG_SANITIZE_FILTER}")
  endif()
  add_test(NAME ${name} COMMAND ${name} --gtest_color=no ${filter}
           WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  if(TMRRT_SANITIZE)
    math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * 6")  # ASan + UBSan run the episodes ~5-10x slower
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT})
endfunction()
