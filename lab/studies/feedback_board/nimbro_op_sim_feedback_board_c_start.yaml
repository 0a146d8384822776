# Trial #6 of lab/studies/feedback_board/nimbro_op_sim_feedback_board.yaml (its trials: lab/studies/feedback_board/records/nimbro_op_sim_feedback_board_trials.csv):
# of that search's three fastest trials on the boards, the one that walked onto and off the 2 cm board
# without a fall when run for 45 s; the start of lab/studies/feedback_board/nimbro_op_sim_feedback_board_c.yaml.
feedback:
  angle_filter: 0.0
  ankle_pitch:
    dead_band: 0.0
    kd: 0.0
    kp: 0.5506454994339482
    limit: 0.057925257076281426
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
    kp: 0.8146280787363831
    limit: 0.06340299410620244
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
    kd: 0.06022090108175704
    kp: 0.7932359941173523
    limit: 0.1978183470644856
    smoothing: 0.0
  hip_roll:
    dead_band: 0.0
    kd: 0.0
    kp: 0.1878973166297052
    limit: 0.03500421620118719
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
    kp: 0.119216950333287
    limit: 0.025582298831647046
    smoothing: 0.0
  step_timing:
    dead_band: 0.0
    kd: 0.0
    kp: 1.7660779648774274
    limit: 0.35577531235705917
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
