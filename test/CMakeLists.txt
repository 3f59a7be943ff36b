# One folder of tests per component; each component's folder is added when it exists.
foreach(component map2d ompl_frontier octomap_merge assigner sim explore)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
if(TMRRT_ROS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plugins/CMakeLists.txt)
  add_subdirectory(plugins)
endif()
