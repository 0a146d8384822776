# The start of lab/studies/feedback_capture/nimbro_op_sim_feedback_capture.yaml: lab/studies/feedback_push/nimbro_op_sim_feedback_push_181.yaml (#181's
# sagittal gains, feedback_balance.yaml's lateral ones) with the continuous step size step_sagittal off and
# the capture step capture_sagittal on instead (kp 0.6, kd 0.12, limit 0.25: picked by hand from a 2 x 2
# grid of single 3.8 and 4.6 N s forward pushes at t = 12 s).
feedback:
  enabled: true
  imu_timeout: 0.05
  angle_filter: 0.0
  rate_filter: 0.02
  learn_strides: 20.0
  learn_max_deviation: 0.1
  ready_confidence: 0.5
  max_fade_time: 0.5
  correction_speed: 1.0
  min_transition: 0.5
  arm_pitch: {kp: 0.8325709900730452, kd: 0.12201872393476747, dead_band: 0.0, limit: 0.41982654560138577, smoothing: 0.0}
  arm_roll: {kp: 1.2774059468442736, kd: 0.0, dead_band: 0.0, limit: 0.19661714731428864, smoothing: 0.0}
  hip_pitch: {kp: 0.2246791121371904, kd: 0.0777650698182664, dead_band: 0.0, limit: 0.04218141781571713, smoothing: 0.0}
  hip_roll: {kp: 0.10937654356147804, kd: 0.07001062736850447, dead_band: 0.0, limit: 0.12976968757033724, smoothing: 0.0}
  ankle_pitch: {kp: 0.3173672715149902, kd: 0.0, dead_band: 0.0, limit: 0.07609033656899471, smoothing: 0.0}
  ankle_roll: {kp: 0.5867937429637301, kd: 0.0, dead_band: 0.0, limit: 0.09559556737122869, smoothing: 0.0}
  support_foot_pitch: {kp: 0.8018329124234248, kd: 0.0, dead_band: 0.0, limit: 0.16116489276090334, smoothing: 0.0}
  support_foot_roll: {kp: 0.45908416907587357, kd: 0.0, dead_band: 0.0, limit: 0.006770681309884731, smoothing: 0.0}
  step_timing: {kp: 0.7549553556979658, kd: 0.0, dead_band: 0.0, limit: 0.03118799227259563, smoothing: 0.0}
  step_sagittal: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
  step_lateral: {kp: 1.3305342465203962, kd: 0.0, dead_band: 0.0, limit: 0.03551208662902294, smoothing: 0.0}
  capture_sagittal: {kp: 0.6, kd: 0.12, dead_band: 0.0, limit: 0.25, smoothing: 0.0}
  capture_lateral: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
