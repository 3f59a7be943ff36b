cmake_minimum_required(VERSION 3.16)
project(external_strategy CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(catkin REQUIRED COMPONENTS tmrrt_exploration pluginlib)
catkin_package()

add_library(external_strategy SHARED src/nearest_strategy.cpp)
target_include_directories(external_strategy SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(external_strategy ${catkin_LIBRARIES})
target_compile_options(external_strategy PRIVATE -Wall -Wextra -Wpedantic)
