# The push-envelope search, lateral stage: on top of the sagittal gains of
# lab/studies/feedback_push/nimbro_op_sim_feedback_push.yaml's best #181 (lab/studies/feedback_push/nimbro_op_sim_feedback_push_181.yaml),
# the lateral gains with wider ranges than lab/studies/feedback_lateral/nimbro_op_sim_feedback_lateral.yaml and derivative gains
# on the lateral step, the step timing and the arms: six pushes per scenario (once per sixth of the
# step, as in stage c) to the left and to the right at 3.2 and 3.8 N s (config/feedback_balance.yaml
# survives 2.9 and 3.0 at its worst phase, open loop 2.6 and 2.5), forward and sideways walking.
#   rosrun omni_gait tune_gait lab/studies/feedback_push/nimbro_op_sim_feedback_push_lateral.yaml
study: nimbro_op_sim_feedback_push_lateral
storage: nimbro_op_sim_feedback_push_lateral.db   # SQLite next to this file (git-ignored)
start_config: ../../../config/nimbro_op_sim.yaml
feedback: nimbro_op_sim_feedback_push_181.yaml
parameters:
  feedback/hip_roll/kp:       {low: 0.0, high: 1.0, why: "hip roll from the fused roll deviation"}
  feedback/hip_roll/kd:       {low: 0.0, high: 0.2}
  feedback/hip_roll/limit:    {low: 0.0, high: 0.3}
  feedback/ankle_roll/kp:     {low: 0.0, high: 1.5, why: "ankle roll from the fused roll deviation"}
  feedback/ankle_roll/limit:  {low: 0.0, high: 0.25}
  feedback/support_foot_roll/kp:    {low: 0.0, high: 1.0, why: "the support foot's edge"}
  feedback/support_foot_roll/limit: {low: 0.0, high: 0.2}
  feedback/step_lateral/kp:   {low: 0.0, high: 3.0, why: "lateral step size from the fused roll deviation"}
  feedback/step_lateral/kd:   {low: 0.0, high: 0.5}
  feedback/step_lateral/limit: {low: 0.0, high: 0.3}
  feedback/step_timing/kp:    {low: 0.0, high: 3.0, why: "step sooner when falling towards the swing leg"}
  feedback/step_timing/kd:    {low: 0.0, high: 0.5}
  feedback/step_timing/limit: {low: 0.0, high: 0.5}
  feedback/arm_roll/kp:       {low: 0.0, high: 3.0, why: "arm roll as reaction mass"}
  feedback/arm_roll/kd:       {low: 0.0, high: 0.3}
  feedback/arm_roll/limit:    {low: 0.0, high: 0.5}
scenarios:
  - {file: scenarios/feedback_push_multi/left_3.2.yaml}
  - {file: scenarios/feedback_push_multi/right_3.2.yaml}
  - {file: scenarios/feedback_push_multi/left_3.8.yaml}
  - {file: scenarios/feedback_push_multi/right_3.8.yaml}
  - {file: ../../../scenarios/forward.yaml, duration: 20}
  - {file: ../../../scenarios/left.yaml, duration: 20}
objective: {speed: 1.0, overshoot: 0.5, fall: 3.0, tilt: 0.5, heading: 0.5}
trials: 200
workers: 2
backend: in-process
seed: 31
early_stop: true
verify: none
output: nimbro_op_sim_feedback_push_lateral_out   # git-ignored
