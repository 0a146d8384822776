# The Python binding: omni_gait._omni_gait (pybind11, Debian's pybind11-dev) of the engine,
# the robot layer and the simulator core, behind the package python/omni_gait (its source beside it,
# python/omni_gait/_omni_gait.cpp; catkin_python_setup in
# CMakeLists.txt). Built into the devel space's Python package folder, installed beside it.
find_package(pybind11 CONFIG QUIET)
if(pybind11_FOUND AND TARGET omni_gait_sim AND TARGET omni_gait_probe)
  # The static libraries go into a shared module: position-independent code (the same arithmetic).
  set_property(TARGET omni_gait_sim omni_gait_robot omni_gait_mesh PROPERTY POSITION_INDEPENDENT_CODE ON)
  # A plain MODULE library on pybind11::module (what pybind11_add_module does, in terms catkin_lint
  # can follow): the extension's name, hidden symbols.
  add_library(omni_gait_python MODULE python/omni_gait/_omni_gait.cpp)
  set_target_properties(omni_gait_python PROPERTIES OUTPUT_NAME _omni_gait PREFIX ""
    SUFFIX "${PYTHON_MODULE_EXTENSION}" CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_PYTHON_DESTINATION})
  target_include_directories(omni_gait_python PRIVATE include src src/sim)
  target_link_libraries(omni_gait_python PRIVATE pybind11::module omni_gait_probe omni_gait_controller omni_gait_sim
  omni_gait_robot omni_gait_yaml)
  install(TARGETS omni_gait_python LIBRARY DESTINATION ${CATKIN_PACKAGE_PYTHON_DESTINATION})
  if(CATKIN_ENABLE_TESTING)
    add_rostest(test/python/python_binding.test DEPENDENCIES omni_gait_python walk_probe gait_pattern)
  endif()
else()
  message(STATUS "omni_gait: no pybind11 (apt-get install pybind11-dev) or no simulator: no Python binding")
endif()
