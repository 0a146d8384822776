<?xml version="1.0"?>
<!-- Latency / jitter benchmark of the gait node on loopback, wall time:
       roslaunch omni_gait bench_node.launch [samples:=500] [realtime_priority:=0] [urdf:=FILE] -->
<launch>
  <arg name="samples" default="500"/>
  <arg name="realtime_priority" default="0" doc="SCHED_FIFO priority of the control thread, 0 = off"/>
  <!-- the benchmark's own threads: two below the node's control thread -->
  <arg name="bench_priority" value="$(eval max(0, int(realtime_priority) - 2))"/>
  <arg name="urdf" default="$(find omni_gait)/test/node/test_robot.urdf"/>
  <include file="$(find omni_gait)/launch/gait.launch">
    <arg name="urdf" value="$(arg urdf)"/>
    <arg name="output" value="log"/>
  </include>
  <param name="gait_node/realtime_priority" value="$(arg realtime_priority)"/>
  <node pkg="omni_gait" type="bench_node" name="bench_node"
        args="--samples $(arg samples) --realtime-priority $(arg bench_priority)"
        output="screen" required="true"/>
</launch>
