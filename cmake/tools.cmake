# Tools on top of the simulator core and the engine (no ROS): walk_probe, an in-process open-loop
# walking experiment for finding and tuning parameters.
# walk_probe drives the engine with gait_node's URDF loader (omni_gait_urdf): the same leg
# geometry, joint limits and joint signs as gait_node.
add_executable(walk_probe src/tools/walk_probe.cpp)
target_link_libraries(walk_probe omni_gait_sim omni_gait_yaml omni_gait_urdf)
target_compile_definitions(walk_probe PRIVATE OMNI_GAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(walk_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS walk_probe RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
