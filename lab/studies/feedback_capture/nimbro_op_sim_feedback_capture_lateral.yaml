# The capture step searched for the lateral push envelope (issue 15's goal: twice the open loop's worst
# phase, left 5.2 and right 5.0 N s): on top of lab/studies/feedback_capture/nimbro_op_sim_feedback_capture.yaml's best #225 (its
# sagittal gains fixed; lab/studies/feedback_capture/nimbro_op_sim_feedback_capture_lateral_start.yaml), the lateral capture step
# and the lateral actions in the ranges of lab/studies/feedback_lateral/nimbro_op_sim_feedback_lateral.yaml (whose best, the
# lateral gains of config/feedback_balance.yaml, no wider search has beaten); one push per phase at six
# phases of the shipped set's cycle (0.613 s) to the left and to the right at 3.6 and 5.2 N s, forward
# and sideways walking.
#   rosrun omni_gait tune_gait lab/studies/feedback_capture/nimbro_op_sim_feedback_capture_lateral.yaml
study: nimbro_op_sim_feedback_capture_lateral
storage: nimbro_op_sim_feedback_capture_lateral.db   # SQLite next to this file (git-ignored)
start_config: ../../../config/nimbro_op_sim.yaml
feedback: nimbro_op_sim_feedback_capture_lateral_start.yaml
parameters:
  feedback/capture_lateral/kp:    {low: 0.0, high: 2.0, why: "capture step sideways: where the outer swing foot lands"}
  feedback/capture_lateral/kd:    {low: 0.0, high: 0.4}
  feedback/capture_lateral/limit: {low: 0.0, high: 0.4}
  feedback/hip_roll/kp:       {low: 0.0, high: 0.5, why: "hip roll from the fused roll deviation"}
  feedback/hip_roll/kd:       {low: 0.0, high: 0.15}
  feedback/hip_roll/limit:    {low: 0.0, high: 0.2}
  feedback/ankle_roll/kp:     {low: 0.0, high: 1.0, why: "ankle roll from the fused roll deviation"}
  feedback/ankle_roll/limit:  {low: 0.0, high: 0.15}
  feedback/support_foot_roll/kp:    {low: 0.0, high: 1.0, why: "the support foot's edge"}
  feedback/support_foot_roll/limit: {low: 0.0, high: 0.1}
  feedback/step_lateral/kp:   {low: 0.0, high: 1.5, why: "continuous lateral step size"}
  feedback/step_lateral/limit: {low: 0.0, high: 0.15}
  feedback/step_timing/kp:    {low: 0.0, high: 2.0, why: "step sooner when falling towards the swing leg"}
  feedback/step_timing/kd:    {low: 0.0, high: 0.3}
  feedback/step_timing/limit: {low: 0.0, high: 0.4}
  feedback/arm_roll/kp:       {low: 0.0, high: 2.0, why: "arm roll as reaction mass"}
  feedback/arm_roll/limit:    {low: 0.0, high: 0.3}
scenarios:
  - {file: scenarios/feedback_capture/left_3.6_0.yaml}
  - {file: scenarios/feedback_capture/left_3.6_1.yaml}
  - {file: scenarios/feedback_capture/left_3.6_2.yaml}
  - {file: scenarios/feedback_capture/left_3.6_3.yaml}
  - {file: scenarios/feedback_capture/left_3.6_4.yaml}
  - {file: scenarios/feedback_capture/left_3.6_5.yaml}
  - {file: scenarios/feedback_capture/right_3.6_0.yaml}
  - {file: scenarios/feedback_capture/right_3.6_1.yaml}
  - {file: scenarios/feedback_capture/right_3.6_2.yaml}
  - {file: scenarios/feedback_capture/right_3.6_3.yaml}
  - {file: scenarios/feedback_capture/right_3.6_4.yaml}
  - {file: scenarios/feedback_capture/right_3.6_5.yaml}
  - {file: scenarios/feedback_capture/left_5.2_0.yaml}
  - {file: scenarios/feedback_capture/left_5.2_1.yaml}
  - {file: scenarios/feedback_capture/left_5.2_2.yaml}
  - {file: scenarios/feedback_capture/left_5.2_3.yaml}
  - {file: scenarios/feedback_capture/left_5.2_4.yaml}
  - {file: scenarios/feedback_capture/left_5.2_5.yaml}
  - {file: scenarios/feedback_capture/right_5.2_0.yaml}
  - {file: scenarios/feedback_capture/right_5.2_1.yaml}
  - {file: scenarios/feedback_capture/right_5.2_2.yaml}
  - {file: scenarios/feedback_capture/right_5.2_3.yaml}
  - {file: scenarios/feedback_capture/right_5.2_4.yaml}
  - {file: scenarios/feedback_capture/right_5.2_5.yaml}
  - {file: ../../../scenarios/forward.yaml, duration: 20}
  - {file: ../../../scenarios/left.yaml, duration: 20}
objective: {speed: 1.0, overshoot: 0.5, fall: 3.0, tilt: 0.5, heading: 0.5}
trials: 200
workers: 2
backend: in-process
seed: 19
early_stop: true
verify: none
output: nimbro_op_sim_feedback_capture_lateral_out   # git-ignored
