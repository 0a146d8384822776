# A project outside omni_gait that uses the engine the way docs/engine.md says (test_engine_export.cpp
# configures it against an install prefix or a catkin devel space through CMAKE_PREFIX_PATH).
cmake_minimum_required(VERSION 3.10)
project(omni_gait_user CXX)

find_package(omni_gait 0.1 REQUIRED)
# Which config was found: the test checks that it is the one under test, not another on the machine.
message(STATUS "omni_gait config: ${omni_gait_DIR}")

add_executable(app main.cpp)
target_link_libraries(app PRIVATE omni_gait::engine)
