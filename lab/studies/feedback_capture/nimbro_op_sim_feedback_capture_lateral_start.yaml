# The start of lab/studies/feedback_capture/nimbro_op_sim_feedback_capture_lateral.yaml: lab/studies/feedback_capture/nimbro_op_sim_feedback_capture.yaml's
# best trial #225 (its sagittal gains, feedback_balance.yaml's lateral ones) with the lateral capture step
# on (kp 0.6, kd 0.12, limit 0.2: the sagittal start's gains).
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
  arm_roll: {kp: 1.2774059468442736, kd: 0.0, dead_band: 0.0, limit: 0.19661714731428864, smoothing: 0.0}
  hip_pitch: {kp: 0.1501228242990931, kd: 0.05810899749268737, dead_band: 0.0, limit: 0.06237880393500059, smoothing: 0.0}
  hip_roll: {kp: 0.10937654356147804, kd: 0.07001062736850447, dead_band: 0.0, limit: 0.12976968757033724, smoothing: 0.0}
  ankle_pitch: {kp: 0.4155662466386853, kd: 0.0, dead_band: 0.0, limit: 0.12798613227968827, smoothing: 0.0}
  ankle_roll: {kp: 0.5867937429637301, kd: 0.0, dead_band: 0.0, limit: 0.09559556737122869, smoothing: 0.0}
  support_foot_pitch: {kp: 0.6383517988479758, kd: 0.0, dead_band: 0.0, limit: 0.1860076173897248, smoothing: 0.0}
  support_foot_roll: {kp: 0.45908416907587357, kd: 0.0, dead_band: 0.0, limit: 0.006770681309884731, smoothing: 0.0}
  step_timing: {kp: 0.7549553556979658, kd: 0.0, dead_band: 0.0, limit: 0.03118799227259563, smoothing: 0.0}
  step_sagittal: {kp: 0.3210609095740885, kd: 0.034416193848133866, dead_band: 0.0, limit: 0.04095204929081431, smoothing: 0.0}
  step_lateral: {kp: 1.3305342465203962, kd: 0.0, dead_band: 0.0, limit: 0.03551208662902294, smoothing: 0.0}
  capture_sagittal: {kp: 0.5231933755694297, kd: 0.09917121409867105, dead_band: 0.0, limit: 0.33402602398263814, smoothing: 0.0}
  capture_lateral: {kp: 0.6, kd: 0.12, dead_band: 0.0, limit: 0.2, smoothing: 0.0}
