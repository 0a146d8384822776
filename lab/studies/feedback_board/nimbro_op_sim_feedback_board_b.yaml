# The board search again (lab/studies/feedback_board/nimbro_op_sim_feedback_board.yaml, whose 30 s runs ended before a robot
# could get past the board, so that crossing scored little more than stopping in front of it): 45 s
# board runs, the forward push at a low weight, warm start from that search's 40 best.
#   rosrun omni_gait tune_gait lab/studies/feedback_board/nimbro_op_sim_feedback_board_b.yaml
study: nimbro_op_sim_feedback_board_b
storage: nimbro_op_sim_feedback_board_b.db   # SQLite next to this file (git-ignored)
start_config: ../../../config/nimbro_op_sim.yaml
feedback: ../feedback_sagittal/feedback_hand_picked.yaml   # the hand-picked gains (lab/studies/feedback_sagittal/feedback_sagittal.yaml until lab/studies/feedback_sagittal/nimbro_op_sim_feedback_knees.yaml)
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
  feedback/step_timing/limit: {low: 0.0, high: 0.4}
scenarios:
  - {file: scenarios/feedback_board_2cm_long.yaml, weight: 3}
  - {file: scenarios/feedback_board_1cm_long.yaml, weight: 2}
  - {file: ../../../scenarios/forward.yaml, duration: 20}
  - {file: ../feedback_sagittal/scenarios/feedback_push_forward.yaml, weight: 0.5}
objective: {speed: 1.0, overshoot: 0.5, fall: 3.0, tilt: 0.5, heading: 0.5}
warm_start: {study: nimbro_op_sim_feedback_board, storage: nimbro_op_sim_feedback_board.db, best: 40}
trials: 160
workers: 2
backend: in-process
seed: 17
early_stop: true
verify: none
output: nimbro_op_sim_feedback_board_b_out   # git-ignored
