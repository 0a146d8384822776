# tune_gait spec, fourth stage of the robust search: only the two backward-walking parameters, the
# backward step length C11 and the backward lean C19 (they act only when Vx < 0: every other
# scenario's score stays as it was), from stage c's pick (lab/studies/gait_robust/nimbro_op_sim_robust_c_pick.yaml,
# lab/studies/gait_robust/nimbro_op_sim_robust_c.yaml), which walks backward at only 60 % of -0.12 m/s (walk_probe:
# a longer backward step walks faster without a fall on the nominal robot). The same 13 scenarios,
# weights, objective, randomization and pick rule as stage c, so the scores compare. Run from the
# repository root:
#   source scripts/env.sh && rosrun omni_gait tune_gait lab/studies/gait_robust/nimbro_op_sim_robust_d.yaml
study: nimbro_op_sim_robust_d
storage: nimbro_op_sim_robust_d.db   # SQLite next to this file (git-ignored)
start_config: nimbro_op_sim_robust_c_pick.yaml   # stage c's pick, #202
parameters:
  C11: {low: 0.04, high: 0.18, why: "backward step length"}
  C19: {low: -0.08, high: 0.08, why: "lean walking backward"}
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
  servo_scale:
    compliance_slope: [0.6875, 1.5]  # every servo's slope times this: servo gain x0.67 .. x1.45 (32 -> 22 .. 48, knees 8 -> 5.5 .. 12)
  servo:
    latency: [0.004, 0.014]          # [s]
    backlash: [0.003, 0.009]         # [rad], the e-manual's 20 arcmin = 0.0058
  voltage: [12.0, 14.8]              # [V]: 8.4 .. 10 N m stall torque
  sim:
    mu: [0.45, 1.1]                  # floor friction
  floor_tilt: 0.01745                # up to 1 deg [rad]
  masses: 0.12                       # each link's mass x U(0.88, 1.12)
  trunk_com: 0.01                    # [m]
trials: 40
workers: 2
backend: in-process
seed: 3
verify: ros
output: nimbro_op_sim_robust_d_out   # git-ignored; the result is copied to config/nimbro_op_sim.yaml
min_max_velocity: {x: 0.25, y: 0.08, phi: 0.5}   # the issue's speed goals: the pick must reach them at gait velocity 1
