# The feedback's sagittal gains searched on the worst-phase problem: one push per phase, six phases of
# a cycle as push_bisect.py --t0 12 pushes, forward 2.8 N s and backward 2.6 N s (0.1 N s beyond the
# hand-picked gains' worst phases), and forward walking (lab/studies/feedback_sagittal/nimbro_op_sim_feedback.yaml's three
# pushes per run did not cover the worst phase).
#   rosrun omni_gait tune_gait lab/studies/feedback_sagittal/nimbro_op_sim_feedback_phases.yaml
# Result (120 trials, 6 min 47 s with early stop): no trial survives all twelve pushes. The start
# (the hand-picked gains) falls in 4 (forward phases 1 and 4, backward 0 and 3), the best (#114: hip
# pitch kp 0.286 kd 0.054 limit 0.097, ankle pitch kp 0.403 limit 0.132, step kp 0.448 limit 0.027)
# in 2 (forward 1 and 4). Bisected (push_bisect.py --t0 12, exact push times where the scenarios
# round to 10 ms ticks) its worst phases are forward 2.6, backward 2.5, left 3.1, right 3.0 N s
# against the hand-picked 2.7, 2.5, 3.1, 3.1: not better. The shipped gains stay.
study: nimbro_op_sim_feedback_phases
storage: nimbro_op_sim_feedback_phases.db   # SQLite next to this file (git-ignored)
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
  - {file: scenarios/feedback/forward_0.yaml}
  - {file: scenarios/feedback/forward_1.yaml}
  - {file: scenarios/feedback/forward_2.yaml}
  - {file: scenarios/feedback/forward_3.yaml}
  - {file: scenarios/feedback/forward_4.yaml}
  - {file: scenarios/feedback/forward_5.yaml}
  - {file: scenarios/feedback/backward_0.yaml}
  - {file: scenarios/feedback/backward_1.yaml}
  - {file: scenarios/feedback/backward_2.yaml}
  - {file: scenarios/feedback/backward_3.yaml}
  - {file: scenarios/feedback/backward_4.yaml}
  - {file: scenarios/feedback/backward_5.yaml}
  - {file: ../../../scenarios/forward.yaml, duration: 20}
objective: {speed: 1.0, overshoot: 0.5, fall: 3.0, tilt: 0.5, heading: 0.5}
trials: 120
workers: 2
backend: in-process
seed: 5
early_stop: true
verify: none
output: nimbro_op_sim_feedback_phases_out   # git-ignored
