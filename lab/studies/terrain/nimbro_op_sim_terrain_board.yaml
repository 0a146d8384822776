# The open-loop board crossing alone (issue 10's last goal): the shipped set's step shape searched on
# the nominal robot for the 2 cm and 1 cm boards at 0.12 m/s and flat forward walking only (no pushes,
# no turning, no randomized robots: a separate terrain set may cost on flat ground and elsewhere).
# lab/studies/terrain/nimbro_op_sim_terrain_knees.yaml asked for all of it at once and its 150 trials found none.
#   source scripts/env.sh && rosrun omni_gait tune_gait lab/studies/terrain/nimbro_op_sim_terrain_board.yaml
study: nimbro_op_sim_terrain_board
storage: nimbro_op_sim_terrain_board.db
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
objective: {speed: 1.0, overshoot: 0.5, fall: 3.0, tilt: 0.5, heading: 0.5}
trials: 1500
workers: 2
backend: in-process
seed: 23
early_stop: true
verify: in-process
output: nimbro_op_sim_terrain_board_out
