# Trial #40 of lab/studies/feedback_board/nimbro_op_sim_feedback_board_c.yaml (2 cm board crossed at 4 of 8 edge positions, falls
# at pushes of 1.1 N s in place and turning clockwise at full gait velocity): the start of
# lab/studies/feedback_board/nimbro_op_sim_feedback_board_d.yaml (lab/studies/feedback_board/feedback_board.yaml held it before stage d).
feedback:
  angle_filter: 0.0
  ankle_pitch:
    dead_band: 0.0
    kd: 0.0
    kp: 0.7612092920794996
    limit: 0.08050197898432992
    smoothing: 0.0
  ankle_roll:
    dead_band: 0.0
    kd: 0.0
    kp: 0.0
    limit: 0.0
    smoothing: 0.0
  arm_pitch:
    dead_band: 0.0
    kd: 0.0
    kp: 0.23199490064085934
    limit: 0.06601610549448186
    smoothing: 0.0
  arm_roll:
    dead_band: 0.0
    kd: 0.0
    kp: 0.0
    limit: 0.0
    smoothing: 0.0
  correction_speed: 1.0
  enabled: true
  hip_pitch:
    dead_band: 0.0
    kd: 0.03450560621990888
    kp: 0.5145622735353859
    limit: 0.15584965694856262
    smoothing: 0.0
  hip_roll:
    dead_band: 0.0
    kd: 0.0
    kp: 0.19524033022912643
    limit: 0.07213625189773096
    smoothing: 0.0
  imu_timeout: 0.05
  learn_max_deviation: 0.1
  learn_strides: 20.0
  max_fade_time: 0.5
  min_transition: 0.5
  rate_filter: 0.02
  ready_confidence: 0.5
  step_lateral:
    dead_band: 0.0
    kd: 0.0
    kp: 0.0
    limit: 0.0
    smoothing: 0.0
  step_sagittal:
    dead_band: 0.0
    kd: 0.0
    kp: 0.407081279432031
    limit: 0.009398819969426285
    smoothing: 0.0
  step_timing:
    dead_band: 0.0
    kd: 0.0
    kp: 0.8958827656965019
    limit: 0.36873255722093945
    smoothing: 0.0
  support_foot_pitch:
    dead_band: 0.0
    kd: 0.0
    kp: 0.0
    limit: 0.0
    smoothing: 0.0
  support_foot_roll:
    dead_band: 0.0
    kd: 0.0
    kp: 0.0
    limit: 0.0
    smoothing: 0.0
