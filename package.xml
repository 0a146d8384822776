<?xml version="1.0"?>
<package format="3">
  <name>omni_gait</name>
  <version>0.1.0</version>
  <description>
    Open-loop, model-free, central-pattern-generated omnidirectional walk of Missura and Behnke,
    "Self-stable Omnidirectional Walking with Compliant Joints" (2013): a header-only C++ gait engine
    (Leg Interface, Motion Pattern, Control Interface), a roscpp gait node and an ODE simulator node.
  </description>
  <maintainer email="omni_gait@example.org">omni_gait developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_srvs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>liburdfdom-dev</depend>
  <depend>libode-dev</depend>
  <!-- src/nodelets: sim_node and gait_node as nodelets (Debian's libnodeletlib-dev); no header of
       the package includes nodelet's, so not a build_export dependency -->
  <build_depend>nodelet</build_depend>
  <exec_depend>nodelet</exec_depend>
  <depend>assimp</depend>  <!-- Debian's libassimp-dev: the simulator's mesh-only collisions (mesh_bounds.h) -->

  <build_depend>message_generation</build_depend>
  <build_depend>benchmark</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rosbash</exec_depend>
  <exec_depend>rospack</exec_depend>  <!-- src/share_dir.h: `rospack find omni_gait` -->
  <exec_depend>rviz</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
