# config/feedback_board.yaml's gains with a recorded reference that stays as recorded (learn_strides
# 0: frozen), for walking onto a board that comes before the reference could be learned (README
# "Feedback layer", "A recorded reference"): start it with config/feedback_board_reference.yaml,
#   run_scenario tune/scenarios/board_2cm.yaml --feedback config/feedback_board_recorded.yaml \
#                --reference config/feedback_board_reference.yaml [--in-process]
# The gains below must stay config/feedback_board.yaml's (test_feedback.cpp checks it).
feedback:
  enabled: true            # true: gait_node subscribes to imu (sensor_msgs/Imu) and corrects
  imu_timeout: 0.05         # [s] no good imu sample for longer than this: dropout, corrections fade out within one step
  angle_filter: 0.0         # [s] time constant of the fused angles' low-pass (0: none)
  rate_filter: 0.02         # [s] time constant of the fused angle rates' low-pass (0: none)
  learn_strides: 0.0        # [strides] frozen: the recorded reference stays as recorded (config/feedback_board.yaml: 20)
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
