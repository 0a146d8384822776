# The board search, fourth stage: the board sets of stage c (lab/studies/feedback_board/nimbro_op_sim_feedback_board_c.yaml)
# cross the boards but fall elsewhere (its #40: pushes of 1.1 N s in place at its worst phase, turning
# clockwise at full gait velocity); here the boards (the 2 cm one at two places) together with the
# forward and backward pushes of the feedback searches, backward and clockwise turning at full gait
# velocity and forward walking, from #40 and warm-started from stage c's 20 best.
#   rosrun omni_gait tune_gait lab/studies/feedback_board/nimbro_op_sim_feedback_board_d.yaml
study: nimbro_op_sim_feedback_board_d
storage: nimbro_op_sim_feedback_board_d.db   # SQLite next to this file (git-ignored)
start_config: ../../../config/nimbro_op_sim.yaml
feedback: nimbro_op_sim_feedback_board_d_start.yaml   # stage c #40
parameters:
  feedback/hip_pitch/kp:      {low: 0.0, high: 1.0, why: "hip pitch from the fused pitch deviation"}
  feedback/hip_pitch/kd:      {low: 0.0, high: 0.1}
  feedback/hip_pitch/limit:   {low: 0.0, high: 0.2}
  feedback/ankle_pitch/kp:    {low: 0.0, high: 1.0, why: "ankle pitch from the fused pitch deviation"}
  feedback/ankle_pitch/limit: {low: 0.0, high: 0.15}
  feedback/step_sagittal/kp:  {low: 0.0, high: 1.5, why: "sagittal step size from the fused pitch deviation"}
  feedback/step_sagittal/limit: {low: 0.0, high: 0.2}
  feedback/arm_pitch/kp:      {low: 0.0, high: 2.0, why: "arm swing as reaction mass"}
  feedback/arm_pitch/limit:   {low: 0.0, high: 0.3}
  feedback/hip_roll/kp:       {low: 0.0, high: 1.0, why: "a foot on the board rolls the trunk"}
  feedback/hip_roll/limit:    {low: 0.0, high: 0.15}
  feedback/step_timing/kp:    {low: 0.0, high: 2.0, why: "step sooner when falling towards the swing leg"}
  feedback/step_timing/limit: {low: 0.0, high: 0.45}
  feedback/support_foot_pitch/kp:    {low: 0.0, high: 1.0, why: "the support foot's toes"}
  feedback/support_foot_pitch/limit: {low: 0.0, high: 0.1}
scenarios:
  - {file: scenarios/feedback_board_2cm_long.yaml, weight: 3}
  - {file: scenarios/feedback_board_2cm_long_b.yaml, weight: 3}
  - {file: scenarios/feedback_board_1cm_long.yaml, weight: 1}
  - {file: ../feedback_sagittal/scenarios/feedback_push_forward.yaml}
  - {file: ../feedback_sagittal/scenarios/feedback_push_backward.yaml}
  - {file: ../../scenarios/backward_full.yaml}
  - {file: ../../scenarios/turn_right_full.yaml}
  - {file: ../../../scenarios/forward.yaml, duration: 20}
objective: {speed: 1.0, overshoot: 0.5, fall: 3.0, tilt: 0.5, heading: 0.5}
warm_start: {study: nimbro_op_sim_feedback_board_c, storage: nimbro_op_sim_feedback_board_c.db, best: 20}
trials: 120
workers: 2
backend: in-process
seed: 23
early_stop: true
verify: none
output: nimbro_op_sim_feedback_board_d_out   # git-ignored
