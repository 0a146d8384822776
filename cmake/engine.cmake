# The engine's YAML loader (omni_gait_yaml), the gait_pattern CLI, the engine's unit tests (test_engine)
# and its benchmark (bench_engine).
add_library(omni_gait_yaml src/yaml_config.cpp)
target_include_directories(omni_gait_yaml PUBLIC include src ${EIGEN3_INCLUDE_DIR})
target_link_libraries(omni_gait_yaml PUBLIC omni_gait_engine yaml-cpp)

install(TARGETS omni_gait_yaml ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

add_executable(gait_pattern src/gait_pattern_main.cpp)
target_link_libraries(gait_pattern omni_gait_yaml)
set_target_properties(gait_pattern PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS gait_pattern RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_engine benchmark/bench_engine.cpp)
  target_link_libraries(bench_engine omni_gait_engine benchmark::benchmark)
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_engine
    test/engine/test_leg_interface.cpp
    test/engine/test_motion_pattern.cpp
    test/engine/test_control_interface.cpp
    test/engine/test_config.cpp
    test/engine/test_engine.cpp
    test/engine/test_properties.cpp
    test/engine/test_continuity.cpp
    test/engine/test_fused_angles.cpp
    test/engine/test_limit_cycle_reference.cpp
    test/engine/test_feedback.cpp
    test/engine/test_feedback_correction.cpp
    test/engine/test_feedback_channel.cpp
    test/engine/test_feedback_config.cpp
    test/engine/test_start_stop.cpp
    test/engine/alloc_counter.cpp)
  target_link_libraries(test_engine omni_gait_yaml gtest_main)
  target_compile_definitions(test_engine PRIVATE OMNI_GAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catkin_add_gtest(test_gait_pattern_cli test/engine/test_gait_pattern_cli.cpp)
  target_compile_definitions(test_gait_pattern_cli PRIVATE
    OMNI_GAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GAIT_PATTERN_BIN="$<TARGET_FILE:gait_pattern>")
  target_include_directories(test_gait_pattern_cli PRIVATE src)  # node_param_table.h: the node's rows
  target_link_libraries(test_gait_pattern_cli omni_gait_engine gtest_main)
  add_dependencies(test_gait_pattern_cli gait_pattern)
endif()
