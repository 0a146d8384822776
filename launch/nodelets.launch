<launch>
  <!-- sim_node and gait_node as nodelets (omni_gait/SimNodelet, omni_gait/GaitNodelet) in one
       process, nodelet_host (a nodelet manager, Debian's nodelet library, that loads them itself):
       the simulated robot and the gait in one process, their messages to each other (/clock,
       joint_states, joint_targets) passed within it instead of through the network. The same
       parameters, topics and services as sim.launch + gait.launch:
         roslaunch omni_gait nodelets.launch
         rostopic pub -r 10 /cmd_vel geometry_msgs/Twist '{linear: {x: 0.1}}'
         rosparam set /gait_node/C1 0.03
       lockstep:=true real_time_factor:=0 runs as fast as the gait answers (run_scenario's way);
       with tick_on_clock:=true gait_node ticks inside sim_node's publish of /clock, in its thread
       (~tick_on_clock: no thread hand-off per period; run_scenario's default).
       More nodelets can join it: rosrun nodelet nodelet load PKG/TYPE omni_gait_manager. The
       standard way works as well (`rosrun nodelet nodelet manager` and one `nodelet load
       omni_gait/SimNodelet MANAGER __name:=sim_node` per nodelet), but each loader is a ROS node
       of its own that follows /clock too, and Debian's manager (nodelet 1.10.2) sometimes aborts
       with boost::lock_error at shutdown while a loader unloads its nodelet. -->
  <arg name="config" default="$(find omni_gait)/config/nimbro_op_sim.yaml" doc="gait parameters (YAML), also the start pose"/>
  <arg name="urdf" default="$(find omni_gait)/urdf/omni_gait.urdf"/>
  <arg name="robot" default="" doc="robot description (robot.yaml); empty: canonical joint names, no offsets"/>
  <arg name="servo_config" default="$(find omni_gait)/config/servo.yaml"/>
  <arg name="sim_config" default="$(find omni_gait)/config/sim.yaml"/>
  <arg name="feedback" default="" doc="balance feedback parameters (a feedback: map); empty: off"/>
  <arg name="real_time_factor" default="1.0"/>   <!-- 1 = real time, 0 = as fast as possible -->
  <arg name="lockstep" default="false"/>          <!-- wait for the joint_targets of each control tick -->
  <arg name="lockstep_timeout" default="1.0"/>    <!-- [s wall] -->
  <arg name="rsp" default="true" doc="robot_state_publisher (tf of the links)"/>
  <arg name="tick_on_clock" default="false" doc="gait_node ticks in the thread that delivers /clock (sim_node's)"/>
  <param name="use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(arg urdf)"/>
  <group ns="sim_node">
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="lockstep_timeout" value="$(arg lockstep_timeout)"/>
    <param name="sim_config" value="$(arg sim_config)"/>
    <param name="servo_config" value="$(arg servo_config)"/>
    <param name="robot_config" value="$(arg robot)"/>
    <param name="gait_config" value="$(arg config)"/>
  </group>
  <group ns="gait_node">
    <rosparam if="$(eval robot != '')" command="load" file="$(arg robot)"/>
    <rosparam command="load" file="$(arg config)"/>
    <rosparam if="$(eval feedback != '')" command="load" file="$(arg feedback)"/>
    <param if="$(arg tick_on_clock)" name="tick_on_clock" value="1"/>
  </group>
  <node pkg="omni_gait" type="nodelet_host" name="omni_gait_manager" output="screen" required="true"
        args="sim_node=omni_gait/SimNodelet gait_node=omni_gait/GaitNodelet"/>
  <node if="$(arg rsp)" pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <param name="publish_frequency" value="100"/>
  </node>
</launch>
