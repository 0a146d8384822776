# gait_node (roscpp) and its library omni_gait_node_lib (URDF / rosparam loaders), its tests and benchmark.
add_library(omni_gait_node_lib STATIC
  src/node/node_params.cpp
  src/node/gait_node.cpp)
target_include_directories(omni_gait_node_lib PUBLIC
  include src ${catkin_INCLUDE_DIRS} ${URDFDOM_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})
target_link_libraries(omni_gait_node_lib PUBLIC omni_gait_engine omni_gait_controller omni_gait_robot omni_gait_yaml ${catkin_LIBRARIES} ${URDFDOM_LINK_LIBRARIES})
add_dependencies(omni_gait_node_lib ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})

add_executable(gait_node src/node/gait_node_main.cpp)
target_link_libraries(gait_node omni_gait_node_lib)
set_target_properties(gait_node PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS gait_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Latency / jitter benchmark (a program, not a test): see benchmark/bench_node.cpp.
if(EXISTS ${PROJECT_SOURCE_DIR}/benchmark/bench_node.cpp)
  add_executable(bench_node benchmark/bench_node.cpp)
  target_include_directories(bench_node PRIVATE include src ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})
  target_link_libraries(bench_node ${catkin_LIBRARIES})
  add_dependencies(bench_node ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
  set_target_properties(bench_node PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

# Thread wake-up latency on this machine, same CPU against two CPUs (benchmark/bench_wakeup.cpp).
if(EXISTS ${PROJECT_SOURCE_DIR}/benchmark/bench_wakeup.cpp)
  add_executable(bench_wakeup benchmark/bench_wakeup.cpp)
  target_link_libraries(bench_wakeup Threads::Threads)
  set_target_properties(bench_wakeup PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

if(CATKIN_ENABLE_TESTING)
  if(EXISTS ${PROJECT_SOURCE_DIR}/test/node/test_node_units.cpp)
    # test_handoff.cpp counts heap allocations: the engine tests' operator new (alloc_counter.cpp).
    catkin_add_gtest(test_node_units test/node/test_node_units.cpp test/node/test_node_param_table.cpp
      test/node/test_odometry.cpp test/node/test_handoff.cpp test/engine/alloc_counter.cpp)
    target_link_libraries(test_node_units omni_gait_node_lib)
    target_compile_definitions(test_node_units PRIVATE OMNI_GAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
  file(GLOB _omni_gait_node_tests ${PROJECT_SOURCE_DIR}/test/node/*.test)
  foreach(_t ${_omni_gait_node_tests})
    add_rostest(${_t} DEPENDENCIES gait_node gait_pattern)  # gait_node_values.test runs the CLI
  endforeach()
endif()
