# Install rules: `cmake --build <build> --target install` (or catkin_make install) gives a prefix
# from which roslaunch, rosrun, pluginlib and other packages find everything, without the source
# tree. Included at the end of the top-level CMakeLists.txt, once every target exists.

set(tmrrt_libraries tmrrt_map2d tmrrt_ompl_frontier tmrrt_octomap_merge tmrrt_robot_interface
                    tmrrt_assigner tmrrt_pipeline tmrrt_sim tmrrt_explore_lib)
set(tmrrt_tools tmrrt_explore tmrrt_merge make_maps sim_run frontier_demo)
set(tmrrt_header_dirs map2d ompl_frontier octomap_merge assigner sim explore)

if(TMRRT_ROS)
  list(APPEND tmrrt_libraries tmrrt_ros tmrrt_nodelets tmrrt_strategy_plugins tmrrt_sim_ros)
  list(APPEND tmrrt_header_dirs plugins)
  set(tmrrt_lib_dir ${CATKIN_PACKAGE_LIB_DESTINATION})
  set(tmrrt_bin_dir ${CATKIN_PACKAGE_BIN_DESTINATION})
  set(tmrrt_include_dir ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
  set(tmrrt_share_dir ${CATKIN_PACKAGE_SHARE_DESTINATION})
  # The nodes, where rosrun and roslaunch look for them.
  install(TARGETS tmrrt_assigner_node tmrrt_map_merge_node tmrrt_global_detector_node
                  tmrrt_local_detector_node tmrrt_frontier_filter_node tmrrt_sim_node
          RUNTIME DESTINATION ${tmrrt_bin_dir})
  install(PROGRAMS plugins/scripts/tmrrt_benchmark_external DESTINATION ${tmrrt_bin_dir})
  # pluginlib reads the descriptions at ${prefix}/plugins/ (package.xml's exports).
  install(FILES plugins/nodelet_plugins.xml plugins/strategy_plugins.xml
          DESTINATION ${tmrrt_share_dir}/plugins)
else()
  include(GNUInstallDirs)
  set(tmrrt_lib_dir ${CMAKE_INSTALL_LIBDIR})
  set(tmrrt_bin_dir ${CMAKE_INSTALL_BINDIR})
  set(tmrrt_include_dir ${CMAKE_INSTALL_INCLUDEDIR})
  set(tmrrt_share_dir ${CMAKE_INSTALL_DATADIR}/${PROJECT_NAME})
endif()

foreach(target ${tmrrt_libraries})
  if(TARGET ${target})
    install(TARGETS ${target} LIBRARY DESTINATION ${tmrrt_lib_dir}
                              ARCHIVE DESTINATION ${tmrrt_lib_dir})
  endif()
endforeach()
foreach(target ${tmrrt_tools})
  if(TARGET ${target})
    install(TARGETS ${target} RUNTIME DESTINATION ${tmrrt_bin_dir})
  endif()
endforeach()
foreach(component ${tmrrt_header_dirs})
  install(DIRECTORY ${component}/include/ DESTINATION ${tmrrt_include_dir}
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(DIRECTORY launch config maps DESTINATION ${tmrrt_share_dir})
