<?xml version="1.0"?>
<!-- The demo: the simulated robot walks a scripted tour (forward, sideways, turning, a curve, stop),
     headless, lock-stepped and faster than real time, and ends with a summary table.
       roslaunch omni_gait demo.launch [gui:=true] [tour:=FILE.yaml] [config:=GAIT.yaml] [report:=FILE.json]
     The tour is run by scripts/run_scenario ~attach mode on the nodes started here: sim_node starts
     held (hold_at_start) and the runner acts at the ticks where a command or push is due through
     sim_node's ~hold (see python/omni_gait/ros_backend.py for why that makes the run deterministic). When the tour ends the
     runner exits and takes the launch down (roslaunch says so with its "REQUIRED process has died"
     banner). scripts/main.sh starts this file with run_tour:=false, runs the tour itself and then
     stops the launch, so that the demo ends with the tour's summary. gui:=true adds RViz (the rviz
     package must be installed). -->
<launch>
  <arg name="gui" default="false" doc="start RViz"/>
  <arg name="tour" default="$(find omni_gait)/scenarios/demo_tour.yaml" doc="scenario (commands and pushes only)"/>
  <arg name="config" default="$(find omni_gait)/config/nimbro_op_sim.yaml" doc="gait parameters"/>
  <arg name="report" default="/tmp/omni_gait_demo_tour.json" doc="JSON report of the tour"/>
  <arg name="trajectory" default="/tmp/omni_gait_demo_tour.csv" doc="the trunk's path, CSV t,x,y,z,yaw,tilt"/>
  <arg name="run_tour" default="true" doc="false: only the nodes; the tour is run from outside (scripts/main.sh)"/>

  <param name="use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(find omni_gait)/urdf/omni_gait.urdf"/>

  <!-- sim_node and gait_node as nodelets in one process (launch/nodelets.launch): lock-step runs
       faster when their messages to each other skip the network. -->
  <group ns="sim_node">
    <param name="lockstep" value="true"/>
    <param name="real_time_factor" value="0.0"/>
    <param name="lockstep_timeout" value="30.0"/>
    <param name="lockstep_start_timeout" value="120.0"/>
    <param name="control_period" value="0.01"/>
    <param name="hold_at_start" value="true"/>
    <param name="gait_config" value="$(arg config)"/>   <!-- starts in its halt pose, as run_scenario's runs -->
  </group>
  <group ns="gait_node">
    <rosparam command="load" file="$(arg config)"/>
    <param name="cmd_timeout" value="3600.0"/>   <!-- the runner sends each command once -->
  </group>
  <node pkg="omni_gait" type="nodelet_host" name="omni_gait_manager" required="true" output="log"
        args="sim_node=omni_gait/SimNodelet gait_node=omni_gait/GaitNodelet"/>

  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <param name="publish_frequency" value="100"/>
  </node>

  <node if="$(arg gui)" pkg="rviz" type="rviz" name="rviz" args="-d $(find omni_gait)/rviz/omni_gait.rviz"/>

  <node if="$(arg run_tour)" pkg="omni_gait" type="run_scenario" name="tour" output="screen" required="true"
        args="$(arg tour) --attach --report $(arg report) --trajectory $(arg trajectory)"/>
</launch>
