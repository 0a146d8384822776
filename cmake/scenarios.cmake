# The scenario runner and the tuner (scripts/run_scenario, scripts/tune_gait), and their rostests on the shorter
# scenarios of scenarios/ (each run starts its own master, sim_node and gait_node: nodelets in
# nodelet_host, cmake/nodelets.cmake, or the executables).
catkin_install_python(PROGRAMS scripts/run_scenario scripts/tune_gait DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
if(CATKIN_ENABLE_TESTING AND TARGET sim_node AND TARGET gait_node)
  file(GLOB _omni_gait_scenario_tests ${PROJECT_SOURCE_DIR}/test/scenarios/*.test)
  foreach(_t ${_omni_gait_scenario_tests})
    add_rostest(${_t} DEPENDENCIES sim_node gait_node omni_gait_nodelets nodelet_host walk_probe gait_pattern)
  endforeach()
  # tune_gait (scripts/tune_gait) on the in-process backend.
  file(GLOB _omni_gait_tune_tests ${PROJECT_SOURCE_DIR}/test/tune/*.test)
  foreach(_t ${_omni_gait_tune_tests})
    add_rostest(${_t} DEPENDENCIES walk_probe gait_pattern)
  endforeach()
endif()
