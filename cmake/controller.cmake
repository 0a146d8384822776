# One control period of the gait without ROS (src/controller/gait_controller.h): the command
# mapping, the balance feedback, the engine, the robot layer's targets and the odometry. Used by
# gait_node (node.cmake), walk_probe (tools.cmake) and the Python binding (python.cmake), which
# puts it into a shared module: position-independent code (the same arithmetic).
add_library(omni_gait_controller STATIC src/controller/gait_controller.cpp)
set_target_properties(omni_gait_controller PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(omni_gait_controller PUBLIC include src ${EIGEN3_INCLUDE_DIR})
target_link_libraries(omni_gait_controller PUBLIC omni_gait_engine omni_gait_robot)
if(CATKIN_ENABLE_TESTING AND EXISTS ${PROJECT_SOURCE_DIR}/test/controller/test_gait_controller.cpp)
  # Against the engine, feedback, targets and odometry composed by hand; eq. (20); no allocation
  # in step() (the engine tests' operator new, alloc_counter.cpp).
  catkin_add_gtest(test_gait_controller test/controller/test_gait_controller.cpp test/engine/alloc_counter.cpp)
  target_link_libraries(test_gait_controller omni_gait_controller gtest_main)
  target_compile_definitions(test_gait_controller PRIVATE OMNI_GAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
