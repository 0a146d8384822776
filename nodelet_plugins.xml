<library path="lib/libomni_gait_nodelets">
  <class name="omni_gait/SimNodelet" type="omni_gait::SimNodelet" base_class_type="nodelet::Nodelet">
    <description>sim_node as a nodelet: the ODE simulator of the robot and its compliant servos (src/sim/sim_node.h).</description>
  </class>
  <class name="omni_gait/GaitNodelet" type="omni_gait::GaitNodelet" base_class_type="nodelet::Nodelet">
    <description>gait_node as a nodelet: cmd_vel in, joint targets out (src/node/gait_node.h).</description>
  </class>
  <class name="omni_gait/RecorderNodelet" type="omni_gait::RecorderNodelet" base_class_type="nodelet::Nodelet">
    <description>run_scenario's per-period recording in the nodes' process: ground truth, gait states, joints and targets as one omni_gait/RunRecord per batch on ~record (src/nodelets/recorder.cpp).</description>
  </class>
</library>
