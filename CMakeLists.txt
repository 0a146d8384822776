cmake_minimum_required(VERSION 3.10)
project(omni_gait)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  roscpp std_msgs sensor_msgs geometry_msgs nav_msgs std_srvs rosgraph_msgs tf2_ros tf2_msgs
  message_generation)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED ode)
pkg_check_modules(URDFDOM REQUIRED urdfdom)

# The Python package omni_gait (python/omni_gait, setup.py); its binding: cmake/python.cmake.
catkin_python_setup()

add_message_files(FILES GaitState.msg)
add_service_files(FILES Push.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(
  INCLUDE_DIRS include
  CATKIN_DEPENDS message_runtime roscpp std_msgs geometry_msgs sensor_msgs nav_msgs std_srvs
    rosgraph_msgs
  DEPENDS EIGEN3)

# The gait engine: header-only, standard library and Eigen only (no ROS).
add_library(omni_gait_engine INTERFACE)
target_include_directories(omni_gait_engine INTERFACE include ${EIGEN3_INCLUDE_DIR})

# One file per part of the project, each owned by its issue.
include(cmake/engine.cmake)   # YAML loader, gait_pattern CLI, engine tests and benchmark
# The robot layer (no ROS): URDF + robot description (robot.yaml) -> joint names, signs, zero
# offsets, limits, sagittal leg lengths, halt pose, targets. Used by gait_node, walk_probe, the
# simulator (src/sim/sim_robot.h: roles, leg chains, start pose) and check_robot (and through it by
# run_scenario and tune_gait).
add_library(omni_gait_robot STATIC src/robot/robot_model.cpp src/robot/robot_yaml.cpp)
target_include_directories(omni_gait_robot PUBLIC include src ${URDFDOM_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})
target_link_libraries(omni_gait_robot PUBLIC omni_gait_engine omni_gait_yaml ${URDFDOM_LIBRARIES})
target_link_directories(omni_gait_robot PUBLIC ${URDFDOM_LIBRARY_DIRS})
option(OMNI_GAIT_BUILD_SIM "Build the ODE simulator" ON)
option(OMNI_GAIT_BUILD_NODE "Build the gait node" ON)
if(OMNI_GAIT_BUILD_SIM AND EXISTS ${PROJECT_SOURCE_DIR}/cmake/sim.cmake)
  include(cmake/sim.cmake)            # URDF + ODE simulator node
  include(cmake/tools.cmake)          # walk_probe (simulator core + engine)
endif()
if(OMNI_GAIT_BUILD_NODE)
  include(cmake/node.cmake OPTIONAL)  # gait_node
  include(cmake/scenarios.cmake OPTIONAL)  # scenario runner and its rostests (needs sim_node)
endif()
include(cmake/faults.cmake OPTIONAL)  # fault-injection suite test/faults/ (needs sim_node and gait_node)
include(cmake/python.cmake)           # the Python binding omni_gait._omni_gait (needs the simulator)

install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
install(DIRECTORY config launch urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
