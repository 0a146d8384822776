cmake_minimum_required(VERSION 3.12)  # pkg-config's *_LINK_LIBRARIES
project(omni_gait)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

# A sanitizer build of the tests (scripts/sanitize.sh, its own build folder): every target of the
# package compiled and linked with -fsanitize=<list>, e.g. address,undefined or thread. Empty: none.
set(OMNI_GAIT_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined or thread (scripts/sanitize.sh)")
if(OMNI_GAIT_SANITIZE)
  add_compile_options(-fsanitize=${OMNI_GAIT_SANITIZE} -fno-omit-frame-pointer)
  if(OMNI_GAIT_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)  # the first report ends the program
  endif()
  add_link_options(-fsanitize=${OMNI_GAIT_SANITIZE})
endif()

option(OMNI_GAIT_ENGINE_ONLY "Plain CMake: only the header-only engine (omni_gait::engine), even with catkin" OFF)
option(OMNI_GAIT_BUILD_SIM "Build the ODE simulator and the tools on it (catkin only)" ON)
option(OMNI_GAIT_BUILD_NODE "Build the gait node (catkin only)" ON)

# Without catkin (not installed, hidden with -DCMAKE_DISABLE_FIND_PACKAGE_catkin=TRUE, or
# OMNI_GAIT_ENGINE_ONLY) this is a plain CMake project of the engine alone: CMake and Eigen are all
# it needs. catkin_lint lints catkin packages only, hence the pragmas: catkin is optional here on
# purpose, and the plain branch is no catkin build.
if(NOT OMNI_GAIT_ENGINE_ONLY)
  #catkin_lint: ignore_once missing_required
  find_package(catkin QUIET)
endif()
if(NOT catkin_FOUND)
  #catkin_lint: skip
  include(cmake/engine_only.cmake)
  return()
endif()

find_package(catkin REQUIRED COMPONENTS
  geometry_msgs message_generation nav_msgs roscpp rosgraph_msgs sensor_msgs std_msgs std_srvs tf2_msgs
  tf2_ros)
find_package(Eigen3 REQUIRED NO_MODULE)  # its config: the target Eigen3::Eigen
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)  # bench_wakeup (cmake/node.cmake)
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)  # here once for the rostests of every part
endif()

# The Python package omni_gait (python/omni_gait, setup.py); its binding: cmake/python.cmake.
catkin_python_setup()

add_message_files(FILES GaitState.msg RunRecord.msg)
add_service_files(FILES Push.srv Hold.srv)
generate_messages(DEPENDENCIES geometry_msgs std_msgs)

# The engine's include dir only: the engine is header-only, and the libraries built here (yaml
# loader, robot layer, simulator, node) are the package's own, not an API: no LIBRARIES, whatever
# catkin_lint suggests. CFG_EXTRAS gives catkin users omni_gait::engine as well.
#catkin_lint: ignore missing_export_lib
catkin_package(
  INCLUDE_DIRS include
  CATKIN_DEPENDS geometry_msgs message_runtime nav_msgs roscpp rosgraph_msgs sensor_msgs std_msgs
    std_srvs
  DEPENDS EIGEN3
  CFG_EXTRAS omni_gait-extras.cmake)  # from cmake/omni_gait-extras.cmake.in

# The gait engine: header-only, standard library and Eigen only (no ROS).
include(cmake/engine_target.cmake)

# One file per part of the project, named after what it builds.
include(cmake/engine.cmake)   # YAML loader, gait_pattern CLI, engine tests and benchmark
include(cmake/packaging.cmake)  # the engine alone with plain CMake: its install, find_package test
# urdfdom (the robot layer) and ODE (the simulator) are needed only by the parts that use them.
if(OMNI_GAIT_BUILD_SIM OR OMNI_GAIT_BUILD_NODE)
  include(cmake/robot.cmake)  # URDF + robot.yaml -> joints, limits, legs (no ROS)
  include(cmake/controller.cmake)  # one control period: command, feedback, engine, targets, odometry
endif()
if(OMNI_GAIT_BUILD_SIM AND EXISTS "${PROJECT_SOURCE_DIR}/cmake/sim.cmake")
  # The simulator's include dir src/sim lies in the robot layer's src: its headers are included
  # by their plain names ("simulator.h"); none is installed, so the two ways confuse no user.
  #catkin_lint: ignore ambiguous_include_path
  include(cmake/sim.cmake)            # URDF + ODE simulator node
  include(cmake/tools.cmake)          # walk_probe (simulator core + engine)
endif()
if(OMNI_GAIT_BUILD_NODE)
  # omni_gait_node_lib has the ROS include dirs PUBLIC for its users (gait_node, its tests): it is
  # the package's own library, not exported, so catkin_lint's concern about exported external
  # paths does not apply. For node.cmake only.
  #catkin_lint: ignore external_interface_path
  include(cmake/node.cmake OPTIONAL)  # gait_node
  #catkin_lint: report external_interface_path
  include(cmake/scenarios.cmake OPTIONAL)  # scenario runner and its rostests (needs sim_node)
endif()
include(cmake/faults.cmake OPTIONAL)  # fault-injection suite test/faults/ (needs sim_node and gait_node)
include(cmake/python.cmake)           # the Python binding omni_gait._omni_gait (needs the simulator)
include(cmake/lab.cmake)              # lab/: the studies' smoke test
if(CATKIN_ENABLE_TESTING)
  include(cmake/docs.cmake)           # README.md and docs/: every link, path and rosrun exists
endif()
# After the binding: nodelet's configuration finds Debian's pluginlib, whose ament configuration
# finds Python 3 (the interpreter only), and a pybind11 found after that would look for Python
# that way and miss its headers.
if(TARGET sim_node AND TARGET gait_node)
  include(cmake/nodelets.cmake)       # both nodes as nodelets in one shared library
endif()

install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
# What the installed programs and launch files read at run time, in the package's share folder as in
# the source tree ($(find omni_gait)/..., rospack, src/share_dir.h): config/, launch/, urdf/ (rviz/:
# sim.cmake), and the scenarios of scenarios/ (demo.launch's tour, run_scenario's examples).
install(DIRECTORY config launch urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY scenarios/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/scenarios
  FILES_MATCHING PATTERN "*.yaml")
# Not installed, on purpose (catkin_lint would have them installed): the benchmarks bench_engine,
# bench_sim, bench_node, bench_wakeup, programs for measuring in the devel space (docs/benchmarks.md);
# and the repository's development scripts (scripts/*.sh, count_results.py, plot_*.py,
# urdf/make_urdf.py), which work on the clone and its workspace.
#catkin_lint: ignore uninstalled_target uninstalled_script
