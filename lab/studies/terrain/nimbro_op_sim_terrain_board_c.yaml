# Stage c of lab/studies/terrain/nimbro_op_sim_terrain_board.yaml: around stage b's sets that get onto the 2 cm
# board and fall stepping off it (23 of its trials fell after 8.5 s, past the board's front at
# 0.5 m: late swing start Ct0 0.5-0.8, a forward lean C18 0.07-0.1, the legs' pitch C3 0.03-0.08,
# a wide hip swing C17 0.05-0.06); the start is its trial #196. Fall weight 0.3, no early stop, as b.
#   source scripts/env.sh && rosrun omni_gait tune_gait lab/studies/terrain/nimbro_op_sim_terrain_board_c.yaml
study: nimbro_op_sim_terrain_board_c
storage: nimbro_op_sim_terrain_board_c.db
start_config: nimbro_op_sim_terrain_board_c_start.yaml
parameters:
  C1:  {low: 0.11, high: 0.16, why: "halt leg extension: knee bend"}
  C2:  {low: 0.04, high: 0.09, why: "halt leg roll: stance width"}
  C3:  {low: 0.0, high: 0.09, why: "halt leg pitch: trunk over the feet"}
  C5:  {low: -0.03, high: 0.05, why: "halt foot pitch: toes up clear an edge"}
  C6:  {low: 0.005, high: 0.025, why: "ground push of the support leg"}
  C8:  {low: 0.05, high: 0.2, why: "step height: the swing toe must clear the board's edge"}
  Ct0: {low: 0.4, high: 0.9, why: "swing start timing: lift the foot before it moves forward"}
  C9:  {low: 0.02, high: 0.1, why: "step height per unit gait velocity"}
  Ct1: {low: 2.2, high: 2.9, why: "swing stop timing"}
  C10: {low: 0.05, high: 0.14, why: "forward step length"}
  C17: {low: 0.04, high: 0.07, why: "lateral hip swing"}
  C18: {low: 0.02, high: 0.12, why: "lean walking forward"}
  C25: {low: 0.09, high: 0.11, why: "step frequency"}
  C26: {low: 0.0, high: 0.01, why: "step frequency per unit forward velocity"}
calibrate: [x]
scenarios:
  - {file: ../../scenarios/board_2cm.yaml, weight: 3}
  - {file: ../../scenarios/board_1cm.yaml, weight: 2}
  - {file: ../../../scenarios/forward.yaml, duration: 12}
objective: {speed: 1.0, overshoot: 0.5, fall: 0.3, tilt: 0.5, heading: 0.5}
trials: 800
workers: 2
backend: in-process
seed: 31
early_stop: false
verify: in-process
output: nimbro_op_sim_terrain_board_c_out
