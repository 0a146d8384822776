# The engine's packaging: the engine alone is a plain CMake package (cmake/engine_only.cmake) and catkin's
# config gives omni_gait::engine too (cmake/omni_gait-extras.cmake.in). test_engine_export installs the
# engine with plain CMake (catkin hidden) into a scratch prefix and builds and runs an outside project
# (test/packaging/app: find_package(omni_gait) + omni_gait::engine) against it and against this devel
# space. It runs CMake itself, hence the compiler, CMake and Python of this build.
if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_engine_export test/packaging/test_engine_export.cpp)
  target_link_libraries(test_engine_export gtest_main)
  target_compile_definitions(test_engine_export PRIVATE
    OMNI_GAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ENGINE_EXPORT_WORK_DIR="${PROJECT_BINARY_DIR}/test_engine_export"
    CATKIN_DEVEL_PREFIX_DIR="${CATKIN_DEVEL_PREFIX}"
    CMAKE_COMMAND_BIN="${CMAKE_COMMAND}"
    CXX_COMPILER="${CMAKE_CXX_COMPILER}"
    PYTHON_EXECUTABLE_BIN="${PYTHON_EXECUTABLE}")
endif()
