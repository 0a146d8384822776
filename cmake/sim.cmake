# The simulator: the URDF + ODE core omni_gait_sim (no ROS), sim_node, its tests and benchmark.
pkg_check_modules(ODE REQUIRED ode)  # here, so that only a build with the simulator needs ODE
# assimp (Debian's libassimp-dev, its CMake config: assimp::assimp) reads a mesh-only collision's
# bounding box; only the simulator and check_robot (tools.cmake) use it, through this library.
find_package(assimp REQUIRED)
add_library(omni_gait_mesh STATIC src/sim/mesh_bounds.cpp)
target_include_directories(omni_gait_mesh PUBLIC src/sim ${EIGEN3_INCLUDE_DIR})
target_link_libraries(omni_gait_mesh PRIVATE assimp::assimp)
add_library(omni_gait_sim STATIC
  src/sim/sim_config.cpp
  src/sim/urdf_world.cpp
  src/sim/contacts.cpp
  src/sim/simulator.cpp
  src/sim/sim_robot.cpp)
target_include_directories(omni_gait_sim PUBLIC src/sim ${EIGEN3_INCLUDE_DIR} ${ODE_INCLUDE_DIRS}
  ${URDFDOM_INCLUDE_DIRS})
# The robot layer (omni_gait_robot) gives the simulator the joints' roles, the leg chains and the
# start pose (sim_robot.h).
target_link_libraries(omni_gait_sim PUBLIC omni_gait_robot omni_gait_mesh ${ODE_LINK_LIBRARIES} ${URDFDOM_LINK_LIBRARIES} yaml-cpp)

add_executable(sim_node src/sim/sim_node_main.cpp src/sim/sim_node.cpp)
target_include_directories(sim_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(sim_node omni_gait_sim omni_gait_yaml ${catkin_LIBRARIES})
add_dependencies(sim_node ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
set_target_properties(sim_node PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS sim_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# Headless benchmark: physics steps per second and real-time factor, standing and stepping.
add_executable(bench_sim benchmark/bench_sim.cpp)
target_link_libraries(bench_sim omni_gait_sim omni_gait_engine)
target_compile_definitions(bench_sim PRIVATE OMNI_GAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_sim
    test/sim/test_servo.cpp
    test/sim/test_model.cpp
    test/sim/test_standing.cpp
    test/sim/test_realtime.cpp
    test/sim/test_fidelity.cpp
    test/sim/test_any_robot.cpp
    test/sim/test_mesh.cpp)
  target_link_libraries(test_sim omni_gait_sim omni_gait_engine omni_gait_yaml omni_gait_robot gtest_main)
  target_compile_definitions(test_sim PRIVATE OMNI_GAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  add_rostest_gtest(test_sim_node test/sim/sim_node.test test/sim/test_sim_node.cpp)
  add_rostest(test/sim/sim_lockstep.test DEPENDENCIES test_sim_node)
  add_rostest(test/sim/sim_hold.test DEPENDENCIES test_sim_node)
  if(OMNI_GAIT_BUILD_NODE AND EXISTS "${PROJECT_SOURCE_DIR}/cmake/node.cmake")
    add_rostest(test/sim/sim_gait_lockstep.test DEPENDENCIES test_sim_node)  # needs gait_node
    # as nodelets (cmake/nodelets.cmake, included after this file)
    add_rostest(test/sim/sim_gait_nodelets.test DEPENDENCIES test_sim_node omni_gait_nodelets)
  endif()
  target_include_directories(test_sim_node PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_sim_node ${catkin_LIBRARIES})
  add_dependencies(test_sim_node sim_node ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
  target_compile_definitions(test_sim_node PRIVATE SIM_NODE_BIN="$<TARGET_FILE:sim_node>"
    OMNI_GAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
