# Tools on top of the simulator core and the engine (no ROS): walk_probe, an in-process open-loop
# walking experiment for finding and tuning parameters.
# walk_probe drives the engine through the robot layer (omni_gait_robot): the same leg
# geometry, joint limits and joint signs as gait_node.
# Its run is a library (walk_probe_run.h), which the Python binding calls too (the in-process backend).
add_library(omni_gait_probe STATIC src/tools/walk_probe_run.cpp src/tools/walk_probe_report.cpp)
set_target_properties(omni_gait_probe PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(omni_gait_probe PUBLIC src/tools PRIVATE include src src/sim)
target_link_libraries(omni_gait_probe PUBLIC omni_gait_sim omni_gait_yaml omni_gait_controller omni_gait_robot)
add_executable(walk_probe src/tools/walk_probe.cpp)
target_link_libraries(walk_probe omni_gait_probe)
set_target_properties(walk_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS walk_probe RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# check_robot: what the robot layer and the engine make of a URDF and its robot.yaml, with one line
# per problem saying what to write (src/tools/check_robot.cpp); and, as the simulator, a mesh-only
# collision's bounding box (omni_gait_mesh, sim.cmake).
add_executable(check_robot src/tools/check_robot.cpp)
target_link_libraries(check_robot omni_gait_robot omni_gait_yaml omni_gait_mesh)  # mesh_bounds.h
set_target_properties(check_robot PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS check_robot RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
if(CATKIN_ENABLE_TESTING)
  # check_robot on both robots and broken copies; test/robot/check_kidsize.py (independent FK).
  catkin_add_gtest(test_check_robot test/robot/test_check_robot.cpp)
  target_link_libraries(test_check_robot omni_gait_robot omni_gait_yaml yaml-cpp gtest_main)
  target_compile_definitions(test_check_robot PRIVATE OMNI_GAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CHECK_ROBOT_BIN="$<TARGET_FILE:check_robot>")
  add_dependencies(test_check_robot check_robot)
endif()
if(CATKIN_ENABLE_TESTING)
  # The balance feedback against open loop on a push (walk_probe --feedback, test/fixtures/feedback_sagittal.yaml).
  add_rostest(test/feedback/feedback_push.test DEPENDENCIES walk_probe)
endif()
