# Servo model of sim_node (src/sim/servo.h documents the equations). `default` applies to every
# joint; `preset` (if set) is applied on top to the LEG joints; `joints` override single joints.
# Compliance margin and slope are in Dynamixel units of 300/1024 deg (0.00511 rad); punch in
# 1/1023 of full torque. Choose the stiff preset with the node parameter ~servo_preset:=stiff.
default:                   # EX-106+ / MX-106 class, at the paper's compliance slope 32
  stall_torque: 10.0       # [N m] torque at zero speed, full duty
  no_load_speed: 5.8       # [rad/s] speed at full duty without load
  torque_limit: 1.0        # [1] largest duty (Dynamixel torque limit register / 1023)
  compliance_margin: 1     # [300/1024 deg] dead band: 0.29 deg
  compliance_slope: 32     # [300/1024 deg] full torque 9.4 deg beyond the margin (about 61 N m/rad)
  punch: 32                # [1/1023] smallest duty outside the dead band: 0.31 N m
  viscous_friction: 0.05   # [N m s/rad] gear viscous friction (the motor's back EMF adds 1.7)
  coulomb_friction: 0.1    # [N m] gear Coulomb friction, an ODE friction constraint
  armature: 0.005          # [kg m^2] reflected rotor inertia J_rotor * 225^2 (as in shared/notes)
  latency: 0.004           # [s] command latency (bus, firmware)
  resolution: 0.0015339807878856412   # [rad] position sensor step, 4096 counts per turn
presets:
  stiff:                   # for comparison: a near-rigid position servo (slope 4: full torque at 1.2 deg)
    compliance_slope: 4
    compliance_margin: 0
  compliant:               # the paper's setting, as the default
    compliance_slope: 32
joints:                    # arms: MX-64 class
  left_shoulder_pitch:  {stall_torque: 6.0, no_load_speed: 6.6, armature: 0.003}
  left_shoulder_roll:   {stall_torque: 6.0, no_load_speed: 6.6, armature: 0.003}
  left_elbow:           {stall_torque: 6.0, no_load_speed: 6.6, armature: 0.003}
  right_shoulder_pitch: {stall_torque: 6.0, no_load_speed: 6.6, armature: 0.003}
  right_shoulder_roll:  {stall_torque: 6.0, no_load_speed: 6.6, armature: 0.003}
  right_elbow:          {stall_torque: 6.0, no_load_speed: 6.6, armature: 0.003}
