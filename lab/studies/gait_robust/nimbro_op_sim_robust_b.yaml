# Ran before the robot's knees were made stiffer (every servo at slope 32 then; config/servo.yaml now gives
# the knees slope 8, so this spec's nominal robot differs from the one searched; its absolute
# randomize.servo.compliance_slope sets the knees too). The current stage: nimbro_op_sim_robust_c.yaml.
# tune_gait spec of the shipped parameter set config/nimbro_op_sim.yaml with the honest physics,
# second stage: the first stage (lab/studies/gait_robust/nimbro_op_sim_robust_a.yaml, 140 trials) found no set that walks
# backward (every set without a fall moved forward at 0.02-0.07 m/s when commanded -0.12 m/s: the
# compliant servos give a forward bias), so this stage weights the two backward scenarios x3 and
# starts from the first stage's 20 best trials. Otherwise the same
# (exact solver, MX-106 servo figures with backlash and load-dependent friction, the 10 rad/s and
# URDF joint speed bounds): omnidirectional walking, full-speed backward, starts and stops with
# 1 s stops, pushes of 1.5 N s, scored on the worst of four robots (the nominal one and three drawn
# from the ranges below). Run from the repository root:
#   source scripts/env.sh && rosrun omni_gait tune_gait lab/studies/gait_robust/nimbro_op_sim_robust_b.yaml
study: nimbro_op_sim_robust_b
storage: nimbro_op_sim_robust_b.db   # SQLite next to this file (git-ignored)
start_config: ../../../test/fixtures/nimbro_op_sim_robust_start.yaml
parameters:
  C1:  {low: 0.04, high: 0.12, why: "halt leg extension: knee bend (the knee's 5.8 rad/s needs it)"}
  C2:  {low: 0.04, high: 0.15, why: "halt leg roll: stance width"}
  C3:  {low: -0.06, high: 0.08, why: "halt leg pitch: trunk over the feet"}
  C6:  {low: 0.0, high: 0.03, why: "ground push of the support leg"}
  C8:  {low: 0.04, high: 0.16, why: "step height"}
  C9:  {low: 0.0, high: 0.08, why: "step height per unit gait velocity"}
  Ct1: {low: 1.8, high: 2.9, why: "swing stop timing"}
  C10: {low: 0.05, high: 0.2, why: "forward step length"}
  C11: {low: 0.04, high: 0.18, why: "backward step length"}
  C12: {low: 0.05, high: 0.2, why: "sideways step length"}
  C13: {low: 0.02, high: 0.08, why: "lateral leg spread while stepping sideways"}
  C15: {low: 0.1, high: 0.35, why: "turning step"}
  C17: {low: 0.02, high: 0.07, why: "lateral hip swing: moves the trunk over the support foot"}
  C18: {low: -0.08, high: 0.12, why: "lean walking forward"}
  C19: {low: -0.08, high: 0.08, why: "lean walking backward"}
  C20: {low: -0.15, high: 0.05, why: "lean walking forward and turning"}
  C25: {low: 0.06, high: 0.11, why: "step frequency"}
  C26: {low: 0.0, high: 0.02, why: "step frequency per unit forward velocity"}
calibrate: [x, y, phi]               # per trial: max_velocity = its speed at gait velocity 1
scenarios:
  - {file: ../../../scenarios/forward.yaml, duration: 12}
  - {file: ../../scenarios/backward_full.yaml, weight: 3}
  - {file: ../../../scenarios/backward.yaml, duration: 10, weight: 3}
  - {file: ../../../scenarios/left.yaml, duration: 10}
  - {file: ../../../scenarios/right.yaml, duration: 10}
  - {file: ../../../scenarios/turn_left.yaml, duration: 8}
  - {file: ../../../scenarios/turn_right.yaml, duration: 8}
  - {file: ../../../scenarios/curve.yaml, duration: 10}
  - {file: ../../../scenarios/start_stop_full.yaml}
  - {file: ../../scenarios/push_forward_twice.yaml}
  - {file: ../../scenarios/push_backward_twice.yaml}
  - {file: ../../scenarios/push_left_twice.yaml}
  - {file: ../../scenarios/push_right_twice.yaml}
objective: {speed: 1.0, overshoot: 0.5, fall: 3.0, tilt: 0.5, heading: 0.5}
randomize:                           # the honest-physics issue's ranges, a little wider for the envelope goal
  draws: 3
  include_nominal: true
  score: worst
  seed: 7
  servo:
    compliance_slope: [22, 48]       # servo gain x0.67 .. x1.45
    latency: [0.004, 0.014]          # [s]
    backlash: [0.003, 0.009]         # [rad], the e-manual's 20 arcmin = 0.0058
  voltage: [12.0, 14.8]              # [V]: 8.4 .. 10 N m stall torque
  sim:
    mu: [0.45, 1.1]                  # floor friction
  floor_tilt: 0.01745                # up to 1 deg [rad]
  masses: 0.12                       # each link's mass x U(0.88, 1.12)
  trunk_com: 0.01                    # [m]
trials: 100
warm_start: {study: nimbro_op_sim_robust, storage: nimbro_op_sim_robust.db, best: 20}
workers: 2
backend: in-process
seed: 3
verify: ros
output: nimbro_op_sim_robust_b_out   # git-ignored; the result is copied to config/nimbro_op_sim.yaml
min_max_velocity: {x: 0.25, y: 0.08, phi: 0.5}   # the issue's speed goals: the pick must reach them at gait velocity 1
