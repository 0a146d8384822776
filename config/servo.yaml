# Servo model of sim_node (src/sim/servo.h documents the equations). `default` applies to every
# joint; `roles` override the joints of a role on both sides (hip_yaw, hip_roll, hip_pitch, knee,
# ankle_pitch, ankle_roll, shoulder_pitch, shoulder_roll, elbow: the robot layer finds them through
# the robot description's joint_names); `preset` (if set) is applied on top: its keys to the joints
# with a leg role, its own `roles:` to the joints of those roles; `joints` override single joints by
# URDF joint name (an unknown name is an error).
# Compliance margin and slope are in Dynamixel units of 300/1024 deg (0.00511 rad); punch in
# 1/1023 of full torque. Choose the stiff preset with the node parameter ~servo_preset:=stiff.
default:                   # MX-106 at 14.8 V, at the paper's compliance slope 32 (sources: src/sim/servo.h)
  stall_torque: 10.0       # [N m] torque at zero speed, full duty (e-manual; 8.4 at 12 V)
  no_load_speed: 5.76      # [rad/s] speed at full duty without load (55 rpm; 45 rpm at 12 V)
  torque_limit: 1.0        # [1] Dynamixel torque limit register / 1023
  max_duty: 0.9625         # [1] largest duty the electronics deliver (BAM, measured)
  compliance_margin: 1     # [300/1024 deg] dead band: 0.29 deg
  compliance_slope: 32     # [300/1024 deg] full duty 9.4 deg beyond the margin (about 59 N m/rad)
  punch: 32                # [1/1023] smallest duty outside the dead band: 0.31 N m
  viscous_friction: 0.012  # [N m s/rad] gear viscous friction (BAM M3; the motor's back EMF adds 1.74)
  coulomb_friction: 0.113  # [N m] gear Coulomb friction without load (BAM M3)
  load_friction: 0.216     # [1] Coulomb friction per N m of motor torque (2 x BAM M3's 0.108, see servo.h)
  armature: 0.0249         # [kg m^2] reflected rotor inertia (BAM M3), on the joint's relative motion
  backlash: 0.00582        # [rad] gear play at the output, 20 arcmin (e-manual)
  latency: 0.004           # [s] command latency (bus, firmware)
  resolution: 0.0015339807878856412          # [rad] position sensor step, 4096 counts per turn
  target_resolution: 0.0015339807878856412   # [rad] goal position register step, 4096 per turn
presets:
  stiff:                   # for comparison: a near-rigid position servo (slope 4: full torque at 1.2 deg)
    compliance_slope: 4
    compliance_margin: 0
  compliant:               # the paper's setting on every leg servo, the knees too (the default before the knees were made stiffer; the shipped set then steps in place when commanded backward)
    compliance_slope: 32
roles:                     # knees stiffer; arms: MX-64 at 14.8 V (e-manual 7.3 N m, 78 rpm; BAM M3 friction and armature)
  knee:           {compliance_slope: 8}   # full duty 2.3 deg beyond the margin: the paper found serial legs needed stiffer servos; at slope 32 the knees' sag under the support load cancels a backward step (docs/results.md)
  shoulder_pitch: {stall_torque: 7.3, no_load_speed: 8.17, armature: 0.0112, coulomb_friction: 0.102, viscous_friction: 0.0006, load_friction: 0.152}
  shoulder_roll:  {stall_torque: 7.3, no_load_speed: 8.17, armature: 0.0112, coulomb_friction: 0.102, viscous_friction: 0.0006, load_friction: 0.152}
  elbow:          {stall_torque: 7.3, no_load_speed: 8.17, armature: 0.0112, coulomb_friction: 0.102, viscous_friction: 0.0006, load_friction: 0.152}
joints: {}                 # by URDF joint name, e.g. right_knee: {backlash: 0.01}
