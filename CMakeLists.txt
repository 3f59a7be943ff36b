cmake_minimum_required(VERSION 3.16)
project(tmrrt_exploration VERSION 0.1.0 LANGUAGES CXX)

# ROS-free cores build and test everywhere; the ROS 1 plugins build only when catkin and the ROS
# packages are found (or never with -DTMRRT_WITH_ROS=OFF).
option(TMRRT_WITH_ROS "Build the ROS 1 plugins in plugins/ when catkin is available" ON)
option(TMRRT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TMRRT_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TmrrtHelpers)

# --- third-party libraries (Debian packages) ------------------------------------------------------
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(ompl REQUIRED)
find_package(octomap REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d flann videoio)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)

set(TMRRT_ROS OFF)
if(TMRRT_WITH_ROS)
  find_package(catkin QUIET COMPONENTS
    roscpp nodelet pluginlib actionlib actionlib_msgs tf2 tf2_ros tf2_geometry_msgs nav_msgs
    sensor_msgs geometry_msgs move_base_msgs visualization_msgs std_srvs rosgraph_msgs)
  if(catkin_FOUND)
    set(TMRRT_ROS ON)
  else()
    message(STATUS "tmrrt: catkin/ROS not found - building the ROS-free cores only")
  endif()
endif()

if(TMRRT_ROS)
  set(tmrrt_include_dirs "")
  foreach(component map2d ompl_frontier octomap_merge assigner sim explore)
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${component}/include)
      list(APPEND tmrrt_include_dirs ${component}/include)
    endif()
  endforeach()
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/plugins/include)
    list(APPEND tmrrt_include_dirs plugins/include)
  endif()
  # Every library, so that another package can build on any layer (e.g. a strategy plugin on
  # tmrrt_assigner); DEPENDS carries the include folders the public headers need.
  catkin_package(
    INCLUDE_DIRS ${tmrrt_include_dirs}
    LIBRARIES tmrrt_map2d tmrrt_ompl_frontier tmrrt_octomap_merge tmrrt_robot_interface
              tmrrt_assigner tmrrt_pipeline tmrrt_sim tmrrt_explore_lib tmrrt_ros
    CATKIN_DEPENDS roscpp nodelet pluginlib actionlib tf2_ros nav_msgs move_base_msgs
                   visualization_msgs geometry_msgs
    DEPENDS EIGEN3 OMPL OCTOMAP OpenCV YAML_CPP
  )
endif()

# Tools, benchmarks and tests land in build/bin (ROS nodes go to catkin's devel space instead).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT TMRRT_ROS)
  set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
endif()

enable_testing()

if(TMRRT_FUZZ)
  # Coverage instrumentation for every library the fuzz targets reach.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- components, in dependency order (lowest first) -----------------------------------------------
foreach(component map2d ompl_frontier octomap_merge assigner sim explore)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
if(TMRRT_ROS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plugins/CMakeLists.txt)
  add_subdirectory(plugins)
endif()
if(TMRRT_FUZZ)
  add_subdirectory(test/fuzz)
elseif(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/CMakeLists.txt)
  add_subdirectory(test)
endif()

include(TmrrtInstall)
