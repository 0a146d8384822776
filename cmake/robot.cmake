# The robot layer (no ROS): URDF + robot description (robot.yaml) -> joint names, signs, zero
# offsets, limits, sagittal leg lengths, halt pose, targets. Used by gait_node, walk_probe, the
# simulator (src/sim/sim_robot.h: roles, leg chains, start pose) and check_robot (and through it by
# run_scenario and tune_gait). urdfdom is found here, so only a build with the node or the
# simulator needs it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED urdfdom)
add_library(omni_gait_robot STATIC src/robot/robot_model.cpp src/robot/robot_yaml.cpp)
target_include_directories(omni_gait_robot PUBLIC include src ${URDFDOM_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})
# *_LINK_LIBRARIES: the libraries with their full paths, so no link directories are needed.
target_link_libraries(omni_gait_robot PUBLIC omni_gait_engine omni_gait_yaml ${URDFDOM_LINK_LIBRARIES})
