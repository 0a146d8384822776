# The engine alone, without catkin (see CMakeLists.txt): only CMake and Eigen. Builds nothing (the
# engine is header-only); installs the headers and the exported target omni_gait::engine with a
# package config, for `find_package(omni_gait)` + `target_link_libraries(app omni_gait::engine)`.
#   cmake -S . -B /tmp/og -DOMNI_GAIT_ENGINE_ONLY=ON -DCMAKE_INSTALL_PREFIX=PREFIX && cmake --install /tmp/og
# The ROS parts (yaml loader, robot layer, simulator, node, their tests) need catkin.
message(STATUS "omni_gait: no catkin (or OMNI_GAIT_ENGINE_ONLY): the header-only engine alone")
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The version is package.xml's, as catkin reads it.
file(STRINGS "${PROJECT_SOURCE_DIR}/package.xml" _omni_gait_version REGEX "<version>")
string(REGEX REPLACE ".*<version>[ \t]*([0-9.]+)[ \t]*</version>.*" "\\1" _omni_gait_version
  "${_omni_gait_version}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(${CMAKE_CURRENT_LIST_DIR}/engine_target.cmake)

# The same places as a catkin install: <prefix>/include/omni_gait, <prefix>/share/omni_gait/cmake.
set(_omni_gait_cmake_dir ${CMAKE_INSTALL_DATADIR}/omni_gait/cmake)
install(TARGETS omni_gait_engine EXPORT omni_gait-targets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT omni_gait-targets NAMESPACE omni_gait:: DESTINATION ${_omni_gait_cmake_dir})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/omni_gaitConfig.cmake.in
  ${PROJECT_BINARY_DIR}/omni_gaitConfig.cmake INSTALL_DESTINATION ${_omni_gait_cmake_dir})
# Header-only: the same install serves 32- and 64-bit users (ARCH_INDEPENDENT, CMake >= 3.14).
set(_omni_gait_arch "")
if(NOT CMAKE_VERSION VERSION_LESS 3.14)
  set(_omni_gait_arch ARCH_INDEPENDENT)
endif()
write_basic_package_version_file(${PROJECT_BINARY_DIR}/omni_gaitConfigVersion.cmake
  VERSION ${_omni_gait_version} COMPATIBILITY SameMajorVersion ${_omni_gait_arch})
install(FILES ${PROJECT_BINARY_DIR}/omni_gaitConfig.cmake ${PROJECT_BINARY_DIR}/omni_gaitConfigVersion.cmake
  DESTINATION ${_omni_gait_cmake_dir})
