<library path="lib/libomni_gait_nodelets">
  <class name="omni_gait/SimNodelet" type="omni_gait::SimNodelet" base_class_type="nodelet::Nodelet">
    <description>sim_node as a nodelet: the ODE simulator of the robot and its compliant servos (src/sim/sim_node.h).</description>
  </class>
  <class name="omni_gait/GaitNodelet" type="omni_gait::GaitNodelet" base_class_type="nodelet::Nodelet">
    <description>gait_node as a nodelet: cmd_vel in, joint targets out (src/node/gait_node.h).</description>
  </class>
</library>
