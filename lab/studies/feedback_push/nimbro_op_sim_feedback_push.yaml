# The feedback's sagittal gains searched for the push envelope (issue 15's goal: twice the open loop's
# worst phase), on top of config/feedback_balance.yaml (its lateral gains kept): one push per phase at
# six phases of the shipped set's cycle (0.613 s), forward and backward 3.8 N s (feedback_balance.yaml
# survives 3.2 and 2.9 at its worst phase, open loop 2.3 and 2.3), and forward walking; wider limits
# than lab/studies/feedback_sagittal/nimbro_op_sim_feedback_knees.yaml (whose best saturated every sagittal action under a
# 3.4 N s push) and derivative gains on the step and the arms (a capture-point-like step: kd/kp ~ 1/omega).
#   rosrun omni_gait tune_gait lab/studies/feedback_push/nimbro_op_sim_feedback_push.yaml
study: nimbro_op_sim_feedback_push
storage: nimbro_op_sim_feedback_push.db   # SQLite next to this file (git-ignored)
start_config: ../../../config/nimbro_op_sim.yaml
feedback: ../../../config/feedback_balance.yaml
parameters:
  feedback/hip_pitch/kp:      {low: 0.0, high: 1.0, why: "hip pitch from the fused pitch deviation"}
  feedback/hip_pitch/kd:      {low: 0.0, high: 0.2}
  feedback/hip_pitch/limit:   {low: 0.0, high: 0.3}
  feedback/ankle_pitch/kp:    {low: 0.0, high: 1.0, why: "ankle pitch from the fused pitch deviation"}
  feedback/ankle_pitch/limit: {low: 0.0, high: 0.25}
  feedback/step_sagittal/kp:  {low: 0.0, high: 3.0, why: "sagittal step size from the fused pitch deviation"}
  feedback/step_sagittal/kd:  {low: 0.0, high: 0.5}
  feedback/step_sagittal/limit: {low: 0.0, high: 0.4}
  feedback/arm_pitch/kp:      {low: 0.0, high: 3.0, why: "arm swing as reaction mass"}
  feedback/arm_pitch/kd:      {low: 0.0, high: 0.3}
  feedback/arm_pitch/limit:   {low: 0.0, high: 0.5}
  feedback/support_foot_pitch/kp:    {low: 0.0, high: 1.0, why: "the support foot's toes"}
  feedback/support_foot_pitch/limit: {low: 0.0, high: 0.2}
scenarios:
  - {file: scenarios/feedback_push/forward_0.yaml}
  - {file: scenarios/feedback_push/forward_1.yaml}
  - {file: scenarios/feedback_push/forward_2.yaml}
  - {file: scenarios/feedback_push/forward_3.yaml}
  - {file: scenarios/feedback_push/forward_4.yaml}
  - {file: scenarios/feedback_push/forward_5.yaml}
  - {file: scenarios/feedback_push/backward_0.yaml}
  - {file: scenarios/feedback_push/backward_1.yaml}
  - {file: scenarios/feedback_push/backward_2.yaml}
  - {file: scenarios/feedback_push/backward_3.yaml}
  - {file: scenarios/feedback_push/backward_4.yaml}
  - {file: scenarios/feedback_push/backward_5.yaml}
  - {file: ../../../scenarios/forward.yaml, duration: 20}
objective: {speed: 1.0, overshoot: 0.5, fall: 3.0, tilt: 0.5, heading: 0.5}
trials: 250
workers: 2
backend: in-process
seed: 11
early_stop: true
verify: none
output: nimbro_op_sim_feedback_push_out   # git-ignored
