# Balance feedback for stepping onto and off a board (beyond the paper; README "Feedback layer"): the
# gains tune_gait found on the 2 cm and 1 cm boards for the shipped gait set on its servos, in four
# stages (tune/nimbro_op_sim_feedback_board.yaml, _b, _c, _d; this is stage d's trial #30; records
# tune/results/nimbro_op_sim_feedback_board*). A specialist, not a general set: it crosses the boards
# where open loop and config/feedback_sagittal.yaml fall or stop in front of them, but walking forward
# at full gait velocity it falls after 19 s, backward at full gait velocity after 17 s, its heading
# drifts (up to 37 deg in 45 s on the board runs), and it is weaker against pushes (README). The
# reference must be learned at the walking speed first (about 12 s of walking before the board), or
# recorded: config/feedback_board_recorded.yaml with config/feedback_board_reference.yaml.
#   walk_probe --config config/nimbro_op_sim.yaml --segment 0,0,0,2 --segment 0.4018,0,0,43 \
#              --obstacle 0.3,1.0,0.02,2.15,0,0.01 --feedback config/feedback_board.yaml
#   run_scenario tune/scenarios/feedback_board_2cm_long.yaml --feedback config/feedback_board.yaml
# Measured (0.12 m/s, V~x 0.4018, the board 0.3 m deep with its edge at eight places from x = 1.90 to
# 2.30 m): the 2 cm board crossed at 7 of 8 (falls on it at 2.20 m), the 1 cm board at 8 of 8; open
# loop and config/feedback_sagittal.yaml cross neither anywhere. Through ROS the same runs as
# in-process. Units and meanings of every key: config/feedback.yaml.
feedback:
  enabled: true            # true: gait_node subscribes to imu (sensor_msgs/Imu) and corrects
  imu_timeout: 0.05         # [s] no good imu sample for longer than this: dropout, corrections fade out within one step
  angle_filter: 0.0         # [s] time constant of the fused angles' low-pass (0: none)
  rate_filter: 0.02         # [s] time constant of the fused angle rates' low-pass (0: none)
  learn_strides: 20.0       # [strides] time constant of learning the limit cycle's reference (0: frozen)
  learn_max_deviation: 0.1  # [rad] learning pauses while a fused angle deviates more than this
  ready_confidence: 0.5     # [1] corrections are in full once the reference's confidence here reaches this
  max_fade_time: 0.5        # [s] fades last one step (pi of motion phase), at most this
  correction_speed: 1.0     # [rad/s] joint speed allowed beyond each joint's own pattern speed (still under its limit)
  min_transition: 0.5       # [s] shortest time over which a live change slews in
  # arm angle pitch of both arms from the fused pitch deviation; positive gain: a forward tilt moves the hands back (reaction torque pitches the trunk back, arm mass behind)
  arm_pitch: {kp: 0.36244231074148564, kd: 0.0, dead_band: 0.0, limit: 0.047812908973541415, smoothing: 0.0}
  # arm angle roll of both arms from the fused roll deviation; positive gain: a tilt to the right moves the hands left
  arm_roll: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
  # leg angle pitch of both legs from the fused pitch deviation; positive gain: a forward tilt turns the legs forward (back towards the world vertical, feet under the trunk)
  hip_pitch: {kp: 0.5678144475377757, kd: 0.05170871503987749, dead_band: 0.0, limit: 0.169542445856304, smoothing: 0.0}
  # leg angle roll of both legs from the fused roll deviation; positive gain: a tilt to the right moves the feet right
  hip_roll: {kp: 0.06724467083005495, kd: 0.0, dead_band: 0.0, limit: 0.07404201704633599, smoothing: 0.0}
  # foot angle pitch of both feet from the fused pitch deviation; positive gain: a forward tilt presses the toes down
  ankle_pitch: {kp: 0.9644493566830741, kd: 0.0, dead_band: 0.0, limit: 0.068955040492508, smoothing: 0.0}
  # foot angle roll of both feet from the fused roll deviation; positive gain: a tilt to the right presses the right edges down
  ankle_roll: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
  # foot angle pitch of the support foot only (times max(0, -sin t) of its leg phase); positive gain: a forward tilt presses its toes down
  support_foot_pitch: {kp: 0.03648904166890733, kd: 0.0, dead_band: 0.0, limit: 0.008587114288924214, smoothing: 0.0}
  # foot angle roll of the support foot only; positive gain: a tilt to the right presses its right edge down
  support_foot_roll: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
  # phase rate (24) times 1 + output, from phi sin(tau), the lateral deviation towards the swing leg; positive gain: falling towards the swing leg steps faster, leaning over the support foot slower. kp [1/rad], kd [s/rad], limit [1] <= 0.5
  step_timing: {kp: 0.7496002032571132, kd: 0.0, dead_band: 0.0, limit: 0.4055989725337161, smoothing: 0.0}
  # swing amplitude of (12), times gamma(t), from the fused pitch deviation; positive gain: a forward tilt lengthens the forward step
  step_sagittal: {kp: 0.5758393219664496, kd: 0.0, dead_band: 0.0, limit: 0.06338601370681665, smoothing: 0.0}
  # swing amplitude of (13), times -gamma(t), from the fused roll deviation; positive gain: a tilt to the right steps further right
  step_lateral: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
  # capture step: where the swinging leg's foot lands, from the fused pitch deviation, held from its touchdown through its support; positive gain: a forward tilt places the swing foot further forward
  capture_sagittal: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
  # capture step sideways, from the fused roll deviation, outwards only (a foot never steps across); positive gain: a tilt to the right places the right foot further right
  capture_lateral: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
