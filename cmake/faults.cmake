# The fault-injection suite test/faults/ (bad files for every tool, node
# faults: kills, restarts, silent topics, live parameters; a simulated soak). Every *.test there is a
# rostest; test_faults_units.cpp holds the ROS-free unit tests of the node's reliability pieces.
if(CATKIN_ENABLE_TESTING AND TARGET sim_node AND TARGET gait_node)
  file(GLOB _omni_gait_fault_tests ${PROJECT_SOURCE_DIR}/test/faults/*.test)
  foreach(_t ${_omni_gait_fault_tests})
    add_rostest(${_t} DEPENDENCIES sim_node gait_node omni_gait_nodelets nodelet_host walk_probe gait_pattern)
  endforeach()
endif()
if(CATKIN_ENABLE_TESTING AND TARGET omni_gait_node_lib AND EXISTS "${PROJECT_SOURCE_DIR}/test/faults/test_faults_units.cpp")
  catkin_add_gtest(test_faults_units test/faults/test_faults_units.cpp test/engine/alloc_counter.cpp)
  target_link_libraries(test_faults_units omni_gait_node_lib gtest_main)
endif()
