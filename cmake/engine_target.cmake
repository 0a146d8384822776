# The gait engine as a target: header-only, standard library and Eigen only (no ROS). Included by
# the catkin build and by the plain engine-only build (engine_only.cmake), which installs and
# exports it as omni_gait::engine. The include dir is the source tree's while building and
# <prefix>/include once installed (GNUInstallDirs there; catkin exports no targets, see
# omni_gait-extras.cmake.in).
add_library(omni_gait_engine INTERFACE)
target_include_directories(omni_gait_engine INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Eigen's imported target, not its path: an exported target must not hold this machine's paths.
target_link_libraries(omni_gait_engine INTERFACE Eigen3::Eigen)
target_compile_features(omni_gait_engine INTERFACE cxx_std_17)
set_target_properties(omni_gait_engine PROPERTIES EXPORT_NAME engine)
# The exported name inside this build too, so that code written against an install links the same.
add_library(omni_gait::engine ALIAS omni_gait_engine)
