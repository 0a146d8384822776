# The capture step searched for the push envelope (issue 15's goal: twice the open loop's worst phase):
# from lab/studies/feedback_capture/nimbro_op_sim_feedback_capture_start.yaml (#181's sagittal gains with the capture step in place
# of the continuous step size), the capture step's gains, the continuous step size (it may come back),
# the other sagittal actions and the corrections' joint speed margin; one push per phase at six phases of
# the shipped set's cycle (0.613 s), forward and backward, at 3.4 and at 4.6 N s (open loop: 2.3 at the
# worst phase; #181: forward 3.8, backward 2.6), and forward walking.
#   rosrun omni_gait tune_gait lab/studies/feedback_capture/nimbro_op_sim_feedback_capture.yaml
study: nimbro_op_sim_feedback_capture
storage: nimbro_op_sim_feedback_capture.db   # SQLite next to this file (git-ignored)
start_config: ../../../config/nimbro_op_sim.yaml
feedback: nimbro_op_sim_feedback_capture_start.yaml
parameters:
  feedback/capture_sagittal/kp:    {low: 0.0, high: 2.0, why: "capture step: where the swing foot lands, from the fused pitch deviation"}
  feedback/capture_sagittal/kd:    {low: 0.0, high: 0.4}
  feedback/capture_sagittal/limit: {low: 0.0, high: 0.45}
  feedback/step_sagittal/kp:  {low: 0.0, high: 2.0, why: "continuous sagittal step size"}
  feedback/step_sagittal/kd:  {low: 0.0, high: 0.4}
  feedback/step_sagittal/limit: {low: 0.0, high: 0.3}
  feedback/hip_pitch/kp:      {low: 0.0, high: 1.0, why: "hip pitch from the fused pitch deviation"}
  feedback/hip_pitch/kd:      {low: 0.0, high: 0.2}
  feedback/hip_pitch/limit:   {low: 0.0, high: 0.3}
  feedback/ankle_pitch/kp:    {low: 0.0, high: 1.0, why: "ankle pitch from the fused pitch deviation"}
  feedback/ankle_pitch/limit: {low: 0.0, high: 0.25}
  feedback/arm_pitch/kp:      {low: 0.0, high: 3.0, why: "arm swing as reaction mass"}
  feedback/arm_pitch/kd:      {low: 0.0, high: 0.3}
  feedback/arm_pitch/limit:   {low: 0.0, high: 0.5}
  feedback/support_foot_pitch/kp:    {low: 0.0, high: 1.0, why: "the support foot's toes"}
  feedback/support_foot_pitch/limit: {low: 0.0, high: 0.2}
  feedback/correction_speed:  {low: 0.5, high: 4.0, why: "joint speed beyond the pattern's for the corrections (the swing foot's reach)"}
scenarios:
  - {file: scenarios/feedback_capture/forward_3.4_0.yaml}
  - {file: scenarios/feedback_capture/forward_3.4_1.yaml}
  - {file: scenarios/feedback_capture/forward_3.4_2.yaml}
  - {file: scenarios/feedback_capture/forward_3.4_3.yaml}
  - {file: scenarios/feedback_capture/forward_3.4_4.yaml}
  - {file: scenarios/feedback_capture/forward_3.4_5.yaml}
  - {file: scenarios/feedback_capture/backward_3.4_0.yaml}
  - {file: scenarios/feedback_capture/backward_3.4_1.yaml}
  - {file: scenarios/feedback_capture/backward_3.4_2.yaml}
  - {file: scenarios/feedback_capture/backward_3.4_3.yaml}
  - {file: scenarios/feedback_capture/backward_3.4_4.yaml}
  - {file: scenarios/feedback_capture/backward_3.4_5.yaml}
  - {file: scenarios/feedback_capture/forward_4.6_0.yaml}
  - {file: scenarios/feedback_capture/forward_4.6_1.yaml}
  - {file: scenarios/feedback_capture/forward_4.6_2.yaml}
  - {file: scenarios/feedback_capture/forward_4.6_3.yaml}
  - {file: scenarios/feedback_capture/forward_4.6_4.yaml}
  - {file: scenarios/feedback_capture/forward_4.6_5.yaml}
  - {file: scenarios/feedback_capture/backward_4.6_0.yaml}
  - {file: scenarios/feedback_capture/backward_4.6_1.yaml}
  - {file: scenarios/feedback_capture/backward_4.6_2.yaml}
  - {file: scenarios/feedback_capture/backward_4.6_3.yaml}
  - {file: scenarios/feedback_capture/backward_4.6_4.yaml}
  - {file: scenarios/feedback_capture/backward_4.6_5.yaml}
  - {file: ../../../scenarios/forward.yaml, duration: 20}
objective: {speed: 1.0, overshoot: 0.5, fall: 3.0, tilt: 0.5, heading: 0.5}
trials: 250
workers: 2
backend: in-process
seed: 17
early_stop: true
verify: none
output: nimbro_op_sim_feedback_capture_out   # git-ignored
