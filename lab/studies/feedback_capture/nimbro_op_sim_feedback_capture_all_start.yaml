# The start of lab/studies/feedback_capture/nimbro_op_sim_feedback_capture_all.yaml: lab/studies/feedback_capture/nimbro_op_sim_feedback_capture_lateral.yaml's
# best trial #162 (on lab/studies/feedback_capture/nimbro_op_sim_feedback_capture.yaml's #225).
feedback:
  enabled: true
  imu_timeout: 0.05
  angle_filter: 0.0
  rate_filter: 0.02
  learn_strides: 20.0
  learn_max_deviation: 0.1
  ready_confidence: 0.5
  max_fade_time: 0.5
  correction_speed: 0.9511345680606053
  min_transition: 0.5
  arm_pitch: {kp: 1.0676724065430534, kd: 0.1408494815881111, dead_band: 0.0, limit: 0.34593010091262544, smoothing: 0.0}
  arm_roll: {kp: 0.8316720463756577, kd: 0.0, dead_band: 0.0, limit: 0.23420605685142015, smoothing: 0.0}
  hip_pitch: {kp: 0.1501228242990931, kd: 0.05810899749268737, dead_band: 0.0, limit: 0.06237880393500059, smoothing: 0.0}
  hip_roll: {kp: 0.039836285347543715, kd: 0.13909695881760106, dead_band: 0.0, limit: 0.09584384826130614, smoothing: 0.0}
  ankle_pitch: {kp: 0.4155662466386853, kd: 0.0, dead_band: 0.0, limit: 0.12798613227968827, smoothing: 0.0}
  ankle_roll: {kp: 0.08359765928922858, kd: 0.0, dead_band: 0.0, limit: 0.11987662145821622, smoothing: 0.0}
  support_foot_pitch: {kp: 0.6383517988479758, kd: 0.0, dead_band: 0.0, limit: 0.1860076173897248, smoothing: 0.0}
  support_foot_roll: {kp: 0.9422479637864533, kd: 0.0, dead_band: 0.0, limit: 0.06387314301471331, smoothing: 0.0}
  step_timing: {kp: 1.5984891314577763, kd: 0.011290211315601557, dead_band: 0.0, limit: 0.032959311191826296, smoothing: 0.0}
  step_sagittal: {kp: 0.3210609095740885, kd: 0.034416193848133866, dead_band: 0.0, limit: 0.04095204929081431, smoothing: 0.0}
  step_lateral: {kp: 1.2327554225873278, kd: 0.0, dead_band: 0.0, limit: 0.02322098896278816, smoothing: 0.0}
  capture_sagittal: {kp: 0.5231933755694297, kd: 0.09917121409867105, dead_band: 0.0, limit: 0.33402602398263814, smoothing: 0.0}
  capture_lateral: {kp: 0.9631316775825485, kd: 0.17451935003063895, dead_band: 0.0, limit: 0.3044469885713894, smoothing: 0.0}
