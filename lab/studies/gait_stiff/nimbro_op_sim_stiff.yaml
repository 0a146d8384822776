# tune_gait spec of config/nimbro_op_sim_stiff.yaml: the shipped search (lab/studies/gait_robust/nimbro_op_sim_robust_a.yaml, then _b.yaml)
# with stiff servos (the preset `stiff`: compliance slope 4, margin 0, on the leg servos), so that
# compliant and stiff servos are compared each with a parameter set tuned for it (the honest-physics
# issue). It starts from the shipped (compliant) set.
#   source scripts/env.sh && rosrun omni_gait tune_gait lab/studies/gait_stiff/nimbro_op_sim_stiff.yaml
study: nimbro_op_sim_stiff
storage: nimbro_op_sim_stiff.db
start_config: ../../../config/nimbro_op_sim_compliant.yaml   # the shipped set then (from lab/studies/gait_robust/nimbro_op_sim_robust_b.yaml)
servo: {preset: stiff}
parameters:
  C1:  {low: 0.04, high: 0.12, why: "halt leg extension: knee bend"}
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
calibrate: [x, y, phi]
scenarios:
  - {file: ../../../scenarios/forward.yaml, duration: 12}
  - {file: ../../scenarios/backward_full.yaml}
  - {file: ../../../scenarios/backward.yaml, duration: 10}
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
randomize:                           # as the compliant search, the gain range around the stiff slope
  draws: 3
  include_nominal: true
  score: worst
  seed: 7
  servo:
    compliance_slope: [3, 6]         # servo gain x0.67 .. x1.33 of slope 4
    latency: [0.004, 0.014]
    backlash: [0.003, 0.009]
  voltage: [12.0, 14.8]
  sim:
    mu: [0.45, 1.1]
  floor_tilt: 0.01745
  masses: 0.12
  trunk_com: 0.01
trials: 150
workers: 2
backend: in-process
seed: 5
verify: in-process
output: nimbro_op_sim_stiff_out
