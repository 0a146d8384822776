# The capture-step sets searched in every direction at once (issue 15's goal: twice the open loop's worst
# phase): from lab/studies/feedback_capture/nimbro_op_sim_feedback_capture_all_start.yaml (the lateral search's #162: in place left
# 4.1, right 3.9 N s at the worst phase, but forward 2.7, backward 2.4 and the backward diagonals 2.1-2.3,
# where the sagittal search's #225 it started from had 3.6, 3.0 and 3.4-3.6), both capture steps and the
# actions that differ between the two, in ranges around them; one push per phase at six phases of the
# shipped set's cycle (0.613 s) forward 3.8, backward 3.4, left and right 4.0 N s, the backward diagonals
# 3.6 at three phases each, and forward walking.
#   rosrun omni_gait tune_gait lab/studies/feedback_capture/nimbro_op_sim_feedback_capture_all.yaml
study: nimbro_op_sim_feedback_capture_all
storage: nimbro_op_sim_feedback_capture_all.db   # SQLite next to this file (git-ignored)
start_config: ../../../config/nimbro_op_sim.yaml
feedback: nimbro_op_sim_feedback_capture_all_start.yaml
parameters:
  feedback/capture_sagittal/kp:    {low: 0.2, high: 1.2, why: "capture step: where the swing foot lands"}
  feedback/capture_sagittal/kd:    {low: 0.0, high: 0.25}
  feedback/capture_sagittal/limit: {low: 0.15, high: 0.45}
  feedback/capture_lateral/kp:     {low: 0.3, high: 2.0, why: "capture step sideways"}
  feedback/capture_lateral/kd:     {low: 0.0, high: 0.35}
  feedback/capture_lateral/limit:  {low: 0.1, high: 0.4}
  feedback/step_sagittal/kp:  {low: 0.0, high: 1.0, why: "continuous sagittal step size"}
  feedback/step_sagittal/limit: {low: 0.0, high: 0.1}
  feedback/step_timing/kp:    {low: 0.0, high: 2.5, why: "step sooner when falling towards the swing leg"}
  feedback/step_timing/limit: {low: 0.0, high: 0.2}
  feedback/arm_pitch/kp:      {low: 0.3, high: 2.0, why: "arm swing as reaction mass"}
  feedback/arm_pitch/limit:   {low: 0.1, high: 0.5}
  feedback/arm_roll/kp:       {low: 0.3, high: 2.0, why: "arm roll as reaction mass"}
  feedback/arm_roll/limit:    {low: 0.05, high: 0.35}
  feedback/support_foot_pitch/kp:  {low: 0.0, high: 1.0, why: "the support foot's toes"}
  feedback/support_foot_roll/kp:   {low: 0.0, high: 1.5, why: "the support foot's edge"}
  feedback/hip_roll/kd:       {low: 0.0, high: 0.2, why: "hip roll damping"}
  feedback/ankle_pitch/kp:    {low: 0.0, high: 0.8, why: "ankle pitch from the fused pitch deviation"}
  feedback/correction_speed:  {low: 0.5, high: 3.0, why: "the swing foot's reach"}
scenarios:
  - {file: scenarios/feedback_capture/forward_3.8_0.yaml}
  - {file: scenarios/feedback_capture/backward_3.4_0.yaml}
  - {file: scenarios/feedback_capture/left_4.0_0.yaml}
  - {file: scenarios/feedback_capture/right_4.0_0.yaml}
  - {file: scenarios/feedback_capture/forward_3.8_1.yaml}
  - {file: scenarios/feedback_capture/backward_3.4_1.yaml}
  - {file: scenarios/feedback_capture/left_4.0_1.yaml}
  - {file: scenarios/feedback_capture/right_4.0_1.yaml}
  - {file: scenarios/feedback_capture/forward_3.8_2.yaml}
  - {file: scenarios/feedback_capture/backward_3.4_2.yaml}
  - {file: scenarios/feedback_capture/left_4.0_2.yaml}
  - {file: scenarios/feedback_capture/right_4.0_2.yaml}
  - {file: scenarios/feedback_capture/forward_3.8_3.yaml}
  - {file: scenarios/feedback_capture/backward_3.4_3.yaml}
  - {file: scenarios/feedback_capture/left_4.0_3.yaml}
  - {file: scenarios/feedback_capture/right_4.0_3.yaml}
  - {file: scenarios/feedback_capture/forward_3.8_4.yaml}
  - {file: scenarios/feedback_capture/backward_3.4_4.yaml}
  - {file: scenarios/feedback_capture/left_4.0_4.yaml}
  - {file: scenarios/feedback_capture/right_4.0_4.yaml}
  - {file: scenarios/feedback_capture/forward_3.8_5.yaml}
  - {file: scenarios/feedback_capture/backward_3.4_5.yaml}
  - {file: scenarios/feedback_capture/left_4.0_5.yaml}
  - {file: scenarios/feedback_capture/right_4.0_5.yaml}
  - {file: scenarios/feedback_capture/backward_left_3.6_0.yaml}
  - {file: scenarios/feedback_capture/backward_left_3.6_2.yaml}
  - {file: scenarios/feedback_capture/backward_left_3.6_4.yaml}
  - {file: scenarios/feedback_capture/backward_right_3.6_1.yaml}
  - {file: scenarios/feedback_capture/backward_right_3.6_3.yaml}
  - {file: scenarios/feedback_capture/backward_right_3.6_5.yaml}
  - {file: ../../../scenarios/forward.yaml, duration: 20}
objective: {speed: 1.0, overshoot: 0.5, fall: 3.0, tilt: 0.5, heading: 0.5}
trials: 200
workers: 2
backend: in-process
seed: 23
early_stop: true
verify: none
output: nimbro_op_sim_feedback_capture_all_out   # git-ignored
