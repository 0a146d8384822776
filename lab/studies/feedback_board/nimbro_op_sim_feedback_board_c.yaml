# The board search, third stage: around trial #6 of lab/studies/feedback_board/nimbro_op_sim_feedback_board.yaml, which walked
# onto and off the 2 cm board (and the 1 cm one) without a fall in 45 s runs (large hip pitch gain,
# the step timing); the second stage (board_b), warm-started from the first stage's best scores, had
# not kept it: every one of its trials stops in front of the boards. Ranges around it,
# 45 s board runs, flat forward walking, the forward push at a low weight.
#   rosrun omni_gait tune_gait lab/studies/feedback_board/nimbro_op_sim_feedback_board_c.yaml
study: nimbro_op_sim_feedback_board_c
storage: nimbro_op_sim_feedback_board_c.db   # SQLite next to this file (git-ignored)
start_config: ../../../config/nimbro_op_sim.yaml
feedback: nimbro_op_sim_feedback_board_c_start.yaml
parameters:
  feedback/hip_pitch/kp:      {low: 0.4, high: 1.0, why: "hip pitch from the fused pitch deviation"}
  feedback/hip_pitch/kd:      {low: 0.0, high: 0.1}
  feedback/hip_pitch/limit:   {low: 0.1, high: 0.2}
  feedback/ankle_pitch/kp:    {low: 0.2, high: 0.9, why: "ankle pitch from the fused pitch deviation"}
  feedback/ankle_pitch/limit: {low: 0.02, high: 0.12}
  feedback/step_sagittal/kp:  {low: 0.0, high: 0.5, why: "sagittal step size from the fused pitch deviation"}
  feedback/step_sagittal/limit: {low: 0.0, high: 0.08}
  feedback/arm_pitch/kp:      {low: 0.0, high: 1.5, why: "arm swing as reaction mass"}
  feedback/arm_pitch/limit:   {low: 0.0, high: 0.15}
  feedback/hip_roll/kp:       {low: 0.0, high: 0.5, why: "a foot on the board rolls the trunk"}
  feedback/hip_roll/limit:    {low: 0.0, high: 0.08}
  feedback/step_timing/kp:    {low: 0.5, high: 2.0, why: "step sooner when falling towards the swing leg"}
  feedback/step_timing/limit: {low: 0.1, high: 0.45}
scenarios:
  - {file: scenarios/feedback_board_2cm_long.yaml, weight: 3}
  - {file: scenarios/feedback_board_1cm_long.yaml, weight: 2}
  - {file: ../../../scenarios/forward.yaml, duration: 20}
  - {file: ../feedback_sagittal/scenarios/feedback_push_forward.yaml, weight: 0.5}
objective: {speed: 1.0, overshoot: 0.5, fall: 3.0, tilt: 0.5, heading: 0.5}
trials: 100
workers: 2
backend: in-process
seed: 19
early_stop: true
verify: none
output: nimbro_op_sim_feedback_board_c_out   # git-ignored
