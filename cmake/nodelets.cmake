# sim_node and gait_node as nodelets (src/nodelets/nodelets.cpp, nodelet_plugins.xml), and run_scenario's
# recorder (src/nodelets/recorder.cpp): one shared library of the three, for a nodelet manager
# (nodelet_host, launch/nodelets.launch, run_scenario's default). Debian's nodelet (libnodeletlib-dev) loads plugins through Debian's pluginlib (ROS 2's,
# found by nodelet's configuration), which finds nodelet_plugins.xml through package.xml's export
# and the library in CMAKE_PREFIX_PATH's lib folders.
find_package(nodelet REQUIRED)
# The static libraries go into a shared library: position-independent code (the same arithmetic).
set_property(TARGET omni_gait_sim omni_gait_robot omni_gait_mesh omni_gait_yaml omni_gait_node_lib
  PROPERTY POSITION_INDEPENDENT_CODE ON)
add_library(omni_gait_nodelets SHARED src/nodelets/nodelets.cpp src/nodelets/recorder.cpp src/sim/sim_node.cpp)
target_include_directories(omni_gait_nodelets PRIVATE src src/sim ${catkin_INCLUDE_DIRS} ${nodelet_INCLUDE_DIRS}
  ${pluginlib_INCLUDE_DIRS})
target_link_libraries(omni_gait_nodelets omni_gait_node_lib omni_gait_sim omni_gait_yaml ${catkin_LIBRARIES}
  ${nodelet_LIBRARIES} ${pluginlib_LIBRARIES})
add_dependencies(omni_gait_nodelets ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
set_target_properties(omni_gait_nodelets PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS omni_gait_nodelets LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

# A manager that loads the nodelets named on its command line (no loader processes).
add_executable(nodelet_host src/nodelets/nodelet_host.cpp)
target_include_directories(nodelet_host PRIVATE ${catkin_INCLUDE_DIRS} ${nodelet_INCLUDE_DIRS})
target_link_libraries(nodelet_host ${catkin_LIBRARIES} ${nodelet_LIBRARIES})
set_target_properties(nodelet_host PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS nodelet_host RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
