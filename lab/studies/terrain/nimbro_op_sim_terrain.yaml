# tune_gait spec of config/nimbro_op_sim_terrain.yaml, the parameter set for rough ground: onto,
# across and off a 2 cm and a 1 cm board at 0.12 m/s (the paper's experiment), and flat-ground
# forward walking and pushes so that it stays a usable gait. It starts from the shipped set.
#   source scripts/env.sh && rosrun omni_gait tune_gait lab/studies/terrain/nimbro_op_sim_terrain.yaml
study: nimbro_op_sim_terrain
storage: nimbro_op_sim_terrain.db
start_config: ../../../config/nimbro_op_sim_compliant.yaml   # the shipped set then (from lab/studies/gait_robust/nimbro_op_sim_robust_b.yaml)
servo: {preset: compliant}            # every servo at slope 32, the knees too, as when this search ran
parameters:
  C1:  {low: 0.04, high: 0.12, why: "halt leg extension: knee bend"}
  C2:  {low: 0.04, high: 0.15, why: "halt leg roll: stance width"}
  C3:  {low: -0.06, high: 0.08, why: "halt leg pitch: trunk over the feet"}
  C5:  {low: -0.05, high: 0.1, why: "halt foot pitch: toes up clear an edge"}
  C6:  {low: 0.0, high: 0.03, why: "ground push of the support leg"}
  C8:  {low: 0.06, high: 0.25, why: "step height: the swing toe must clear the board's edge"}
  Ct0: {low: 0.0, high: 0.8, why: "swing start timing: lift the foot before it moves forward"}
  C9:  {low: 0.0, high: 0.1, why: "step height per unit gait velocity"}
  Ct1: {low: 1.8, high: 2.9, why: "swing stop timing"}
  C10: {low: 0.05, high: 0.2, why: "forward step length"}
  C17: {low: 0.02, high: 0.07, why: "lateral hip swing"}
  C18: {low: -0.08, high: 0.12, why: "lean walking forward"}
  C25: {low: 0.06, high: 0.11, why: "step frequency"}
  C26: {low: 0.0, high: 0.02, why: "step frequency per unit forward velocity"}
calibrate: [x]
scenarios:
  - {file: ../../scenarios/board_2cm.yaml, weight: 3}
  - {file: ../../scenarios/board_1cm.yaml, weight: 2}
  - {file: ../../../scenarios/forward.yaml, duration: 12}
  - {file: ../../../scenarios/turn_left.yaml, duration: 8}
  - {file: ../../scenarios/push_forward_twice.yaml}
  - {file: ../../scenarios/push_left_twice.yaml}
objective: {speed: 1.0, overshoot: 0.5, fall: 3.0, tilt: 0.5, heading: 0.5}
randomize:
  draws: 1
  include_nominal: true
  score: worst
  seed: 7
  servo:
    compliance_slope: [26, 40]
    latency: [0.004, 0.010]
  sim:
    mu: [0.6, 1.0]
  masses: 0.08
trials: 150
workers: 2
backend: in-process
seed: 9
verify: in-process
output: nimbro_op_sim_terrain_out
