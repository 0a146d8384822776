# lab/studies/terrain/nimbro_op_sim_terrain.yaml again for the shipped set on its own servos (the knees at slope 8,
# the rest at 32): onto, across and off a 2 cm and a 1 cm board at 0.12 m/s (the paper's experiment),
# flat-ground forward walking, turning and pushes so that it stays a usable gait; the robots drawn
# with servo_scale (a gain factor keeps the knees 4x stiffer than the rest), early stop.
#   source scripts/env.sh && rosrun omni_gait tune_gait lab/studies/terrain/nimbro_op_sim_terrain_knees.yaml
study: nimbro_op_sim_terrain_knees
storage: nimbro_op_sim_terrain_knees.db
start_config: ../../../config/nimbro_op_sim.yaml
parameters:
  C1:  {low: 0.08, high: 0.16, why: "halt leg extension: knee bend"}
  C2:  {low: 0.04, high: 0.15, why: "halt leg roll: stance width"}
  C3:  {low: -0.06, high: 0.08, why: "halt leg pitch: trunk over the feet"}
  C5:  {low: -0.05, high: 0.1, why: "halt foot pitch: toes up clear an edge"}
  C6:  {low: 0.0, high: 0.03, why: "ground push of the support leg"}
  C8:  {low: 0.06, high: 0.25, why: "step height: the swing toe must clear the board's edge"}
  Ct0: {low: 0.0, high: 0.8, why: "swing start timing: lift the foot before it moves forward"}
  C9:  {low: 0.0, high: 0.1, why: "step height per unit gait velocity"}
  Ct1: {low: 1.3, high: 2.9, why: "swing stop timing"}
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
    latency: [0.004, 0.010]
  servo_scale:
    compliance_slope: [0.8125, 1.25]
  sim:
    mu: [0.6, 1.0]
  masses: 0.08
trials: 150
workers: 2
backend: in-process
seed: 11
early_stop: true
verify: in-process
output: nimbro_op_sim_terrain_knees_out
