# The feedback's sagittal gains searched for the shipped set on its own servos (the knees at slope 8):
# one push per phase, six phases of its cycle (0.613 s) as push_bisect.py --t0 12 pushes, forward and
# backward 2.9 N s (0.2 N s beyond the hand-picked gains' worst phases with this set, 2.7 and 2.7;
# open loop 2.3 and 2.3), and forward walking; arm pitch and the support foot's pitch join the
# hand-picked hip, ankle and step gains.
#   rosrun omni_gait tune_gait lab/studies/feedback_sagittal/nimbro_op_sim_feedback_knees.yaml
study: nimbro_op_sim_feedback_knees
storage: nimbro_op_sim_feedback_knees.db   # SQLite next to this file (git-ignored)
start_config: ../../../config/nimbro_op_sim.yaml
feedback: feedback_hand_picked.yaml   # the hand-picked gains (lab/studies/feedback_sagittal/feedback_sagittal.yaml until lab/studies/feedback_sagittal/nimbro_op_sim_feedback_knees.yaml)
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
  feedback/support_foot_pitch/kp:    {low: 0.0, high: 1.0, why: "the support foot's toes"}
  feedback/support_foot_pitch/limit: {low: 0.0, high: 0.1}
scenarios:
  - {file: scenarios/feedback_knees/forward_0.yaml}
  - {file: scenarios/feedback_knees/forward_1.yaml}
  - {file: scenarios/feedback_knees/forward_2.yaml}
  - {file: scenarios/feedback_knees/forward_3.yaml}
  - {file: scenarios/feedback_knees/forward_4.yaml}
  - {file: scenarios/feedback_knees/forward_5.yaml}
  - {file: scenarios/feedback_knees/backward_0.yaml}
  - {file: scenarios/feedback_knees/backward_1.yaml}
  - {file: scenarios/feedback_knees/backward_2.yaml}
  - {file: scenarios/feedback_knees/backward_3.yaml}
  - {file: scenarios/feedback_knees/backward_4.yaml}
  - {file: scenarios/feedback_knees/backward_5.yaml}
  - {file: ../../../scenarios/forward.yaml, duration: 20}
objective: {speed: 1.0, overshoot: 0.5, fall: 3.0, tilt: 0.5, heading: 0.5}
trials: 120
workers: 2
backend: in-process
seed: 7
early_stop: true
verify: none
output: nimbro_op_sim_feedback_knees_out   # git-ignored
