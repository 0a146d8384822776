# tune_gait spec of config/kidsize.yaml, the KidSize robot's parameter set (urdf/kidsize.urdf with its
# description urdf/kidsize.yaml and servos config/kidsize_servo.yaml): the project robot's shipped set
# is the start (it already walks every direction on KidSize, C1-C27 being in units of the leg; its
# max_velocity is calibrated in every trial);
# omnidirectional walking, start/stop, pushes scaled by mass (0.7 N s for 3.0 kg). Run from the
# repository root:
#   source scripts/env.sh && rosrun omni_gait tune_gait tune/kidsize.yaml
study: kidsize
urdf: ../urdf/kidsize.urdf
robot: ../urdf/kidsize.yaml
servo_config: ../config/kidsize_servo.yaml
storage: kidsize.db                  # SQLite next to this file (git-ignored)
start_config: ../config/nimbro_op_sim_compliant.yaml   # the project robot's shipped set then (C1-C27 are in units of the leg)
parameters:
  C2:  {low: 0.04, high: 0.15, why: "halt leg roll: stance width"}
  C3:  {low: -0.06, high: 0.08, why: "halt leg pitch: trunk over the feet"}
  C8:  {low: 0.03, high: 0.12, why: "step height"}
  C10: {low: 0.05, high: 0.2, why: "forward step length"}
  C11: {low: 0.04, high: 0.18, why: "backward step length"}
  C12: {low: 0.05, high: 0.2, why: "sideways step length"}
  C17: {low: 0.02, high: 0.07, why: "lateral hip swing"}
  C18: {low: -0.08, high: 0.12, why: "lean walking forward"}
  C25: {low: 0.06, high: 0.12, why: "step frequency"}
calibrate: [x, y, phi]
min_max_velocity: {x: 0.1, y: 0.06, phi: 0.5}
scenarios:
  - {file: ../scenarios/forward.yaml, duration: 12}
  - {file: ../scenarios/backward.yaml, duration: 10}
  - {file: ../scenarios/left.yaml, duration: 10}
  - {file: ../scenarios/right.yaml, duration: 10}
  - {file: ../scenarios/turn_left.yaml, duration: 8}
  - {file: ../scenarios/turn_right.yaml, duration: 8}
  - {file: ../scenarios/start_stop_full.yaml}
  - {file: ../scenarios/kidsize/push_forward.yaml}
  - {file: ../scenarios/kidsize/push_backward.yaml}
  - {file: ../scenarios/kidsize/push_left.yaml}
  - {file: ../scenarios/kidsize/push_right.yaml}
objective: {speed: 1.0, overshoot: 0.5, fall: 3.0, tilt: 0.5, heading: 0.5}
trials: 120
workers: 1
backend: in-process
seed: 11
verify: ros
output: kidsize_out                  # git-ignored; the result is copied to config/kidsize.yaml
