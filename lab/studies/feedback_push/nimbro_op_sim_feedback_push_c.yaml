# The push-envelope search, stage c: from lab/studies/feedback_push/nimbro_op_sim_feedback_push.yaml's best trial #181
# (lab/studies/feedback_push/nimbro_op_sim_feedback_push_181.yaml: worst phase in place forward 3.8 N s, backward 2.6;
# walking 0.2 m/s forward 3.3, backward 3.2), the same sagittal gains and ranges. Each push scenario
# pushes six times, once per sixth of the step, and at two sizes per direction: a set that survives a
# large push may fall at a smaller one (a stage b, from #181 with one push per phase forward 4.0 and
# backward 3.3 N s, not kept: its best survived forward 4.0 at four of the six phases, yet bisected its
# worst phase survived forward 3.0 and backward 1.9), and forward walking.
#   rosrun omni_gait tune_gait lab/studies/feedback_push/nimbro_op_sim_feedback_push_c.yaml
study: nimbro_op_sim_feedback_push_c
storage: nimbro_op_sim_feedback_push_c.db   # SQLite next to this file (git-ignored)
start_config: ../../../config/nimbro_op_sim.yaml
feedback: nimbro_op_sim_feedback_push_181.yaml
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
  - {file: scenarios/feedback_push_multi/forward_3.4.yaml}
  - {file: scenarios/feedback_push_multi/backward_2.9.yaml}
  - {file: scenarios/feedback_push_multi/forward_4.0.yaml}
  - {file: scenarios/feedback_push_multi/backward_3.4.yaml}
  - {file: ../../../scenarios/forward.yaml, duration: 20}
objective: {speed: 1.0, overshoot: 0.5, fall: 3.0, tilt: 0.5, heading: 0.5}
trials: 200
workers: 2
backend: in-process
seed: 13
early_stop: true
verify: none
output: nimbro_op_sim_feedback_push_c_out   # git-ignored
