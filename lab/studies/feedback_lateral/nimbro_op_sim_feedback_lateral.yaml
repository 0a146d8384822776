# The feedback's lateral gains for the shipped set on its servos, on top of lab/studies/feedback_sagittal/feedback_sagittal.yaml's
# sagittal ones (kept as they are): one push of 2.9 N s per phase to the left and to the right at six
# phases of the cycle (open loop and feedback_sagittal.yaml survive 2.5-2.6 N s at their worst phase),
# forward and sideways walking.
#   rosrun omni_gait tune_gait lab/studies/feedback_lateral/nimbro_op_sim_feedback_lateral.yaml
study: nimbro_op_sim_feedback_lateral
storage: nimbro_op_sim_feedback_lateral.db   # SQLite next to this file (git-ignored)
start_config: ../../../config/nimbro_op_sim.yaml
feedback: ../../../test/fixtures/feedback_sagittal.yaml
parameters:
  feedback/hip_roll/kp:       {low: 0.0, high: 1.0, why: "hip roll from the fused roll deviation"}
  feedback/hip_roll/kd:       {low: 0.0, high: 0.1}
  feedback/hip_roll/limit:    {low: 0.0, high: 0.15}
  feedback/ankle_roll/kp:     {low: 0.0, high: 1.0, why: "ankle roll from the fused roll deviation"}
  feedback/ankle_roll/limit:  {low: 0.0, high: 0.12}
  feedback/support_foot_roll/kp:    {low: 0.0, high: 1.0, why: "the support foot's edge"}
  feedback/support_foot_roll/limit: {low: 0.0, high: 0.1}
  feedback/step_lateral/kp:   {low: 0.0, high: 1.5, why: "lateral step size from the fused roll deviation"}
  feedback/step_lateral/limit: {low: 0.0, high: 0.15}
  feedback/step_timing/kp:    {low: 0.0, high: 2.0, why: "step sooner when falling towards the swing leg"}
  feedback/step_timing/limit: {low: 0.0, high: 0.4}
  feedback/arm_roll/kp:       {low: 0.0, high: 2.0, why: "arm roll as reaction mass"}
  feedback/arm_roll/limit:    {low: 0.0, high: 0.3}
scenarios:
  - {file: scenarios/feedback_lateral/left_0.yaml}
  - {file: scenarios/feedback_lateral/left_1.yaml}
  - {file: scenarios/feedback_lateral/left_2.yaml}
  - {file: scenarios/feedback_lateral/left_3.yaml}
  - {file: scenarios/feedback_lateral/left_4.yaml}
  - {file: scenarios/feedback_lateral/left_5.yaml}
  - {file: scenarios/feedback_lateral/right_0.yaml}
  - {file: scenarios/feedback_lateral/right_1.yaml}
  - {file: scenarios/feedback_lateral/right_2.yaml}
  - {file: scenarios/feedback_lateral/right_3.yaml}
  - {file: scenarios/feedback_lateral/right_4.yaml}
  - {file: scenarios/feedback_lateral/right_5.yaml}
  - {file: ../../../scenarios/forward.yaml, duration: 20}
  - {file: ../../../scenarios/left.yaml, duration: 20}
objective: {speed: 1.0, overshoot: 0.5, fall: 3.0, tilt: 0.5, heading: 0.5}
trials: 150
workers: 2
backend: in-process
seed: 29
early_stop: true
verify: none
output: nimbro_op_sim_feedback_lateral_out   # git-ignored
