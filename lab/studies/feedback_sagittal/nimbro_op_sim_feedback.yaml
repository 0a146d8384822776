# A search of the balance feedback's sagittal gains (issue 15): the shipped gait set, closed loop with
# the hand-picked map (then lab/studies/feedback_sagittal/feedback_sagittal.yaml, now lab/studies/feedback_sagittal/feedback_hand_picked.yaml), its hip pitch, ankle pitch and sagittal step gains searched on
# pushes of 2.6 N s forward and backward (beyond open loop's worst phase) and forward walking.
#   rosrun omni_gait tune_gait lab/studies/feedback_sagittal/nimbro_op_sim_feedback.yaml
# Result (60 trials, 44 s with early stop: 7 scored, 53 stopped): the start (the hand-picked gains)
# falls in the backward pushes; the best (#37: hip pitch kp 0.062 kd 0.078 limit 0.042, ankle pitch
# kp 0.311 limit 0.073, step kp 0.348 limit 0.078) survives all six. But bisected over six phases of
# a cycle (lab/experiments/push_bisect.py --t0 12 --feedback FILE) its worst phase is lower than
# the hand-picked gains': forward 2.4 against 2.7 N s, backward 2.4 against 2.5 (best phases 3.3 and
# 3.2 against 3.2 and 2.9). Three push times do not cover the worst phase: the shipped gains stay.
study: nimbro_op_sim_feedback
storage: nimbro_op_sim_feedback.db   # SQLite next to this file (git-ignored)
start_config: ../../../config/nimbro_op_sim_compliant.yaml   # the shipped set then, on its servos:
servo: {preset: compliant}            # every servo at slope 32, the knees too, as when this search ran
feedback: feedback_hand_picked.yaml   # the hand-picked gains (lab/studies/feedback_sagittal/feedback_sagittal.yaml until lab/studies/feedback_sagittal/nimbro_op_sim_feedback_knees.yaml)
parameters:
  feedback/hip_pitch/kp:      {low: 0.0, high: 1.0, why: "hip pitch from the fused pitch deviation"}
  feedback/hip_pitch/kd:      {low: 0.0, high: 0.1}
  feedback/hip_pitch/limit:   {low: 0.0, high: 0.2}
  feedback/ankle_pitch/kp:    {low: 0.0, high: 1.0, why: "ankle pitch from the fused pitch deviation"}
  feedback/ankle_pitch/limit: {low: 0.0, high: 0.15}
  feedback/step_sagittal/kp:  {low: 0.0, high: 1.5, why: "sagittal step size from the fused pitch deviation"}
  feedback/step_sagittal/limit: {low: 0.0, high: 0.2}
scenarios:
  - {file: scenarios/feedback_push_forward.yaml}
  - {file: scenarios/feedback_push_backward.yaml}
  - {file: ../../../scenarios/forward.yaml, duration: 20}
objective: {speed: 1.0, overshoot: 0.5, fall: 3.0, tilt: 0.5, heading: 0.5}
trials: 60
workers: 2
backend: in-process
seed: 5
early_stop: true
verify: none
output: nimbro_op_sim_feedback_out   # git-ignored
