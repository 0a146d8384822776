# The hand-picked sagittal gains that lab/studies/feedback_sagittal/feedback_sagittal.yaml held until tune_gait's search for the
# shipped set (lab/studies/feedback_sagittal/nimbro_op_sim_feedback_knees.yaml) replaced them: the start of the feedback searches
# (lab/studies/feedback_*/nimbro_op_sim_feedback*.yaml). Its own header, as it was:
# Balance feedback, sagittal (beyond the paper; README "Feedback layer"): hand-picked gains, measured,
# not searched. ON: enabled true; hip pitch and ankle pitch from the fused pitch deviation (PD), and
# the sagittal step size. config/feedback.yaml stays the default (off); load this one instead, e.g.
#   walk_probe --config config/nimbro_op_sim.yaml --feedback lab/studies/feedback_sagittal/feedback_sagittal.yaml ...
#   <rosparam command="load" ns="gait_node" file="$(find omni_gait)/config/feedback_sagittal.yaml"/>
# Measured with config/nimbro_op_sim.yaml in walk_probe (lab/experiments/push_bisect.py --t0 12
# --feedback lab/studies/feedback_sagittal/feedback_sagittal.yaml; the reference is learned in the first ~10 s): the worst
# push phase while stepping in place survives forward 2.7 N s (open loop 2.2), backward 2.5 (2.4),
# left and right 3.1 (3.1); flat ground (20 s at gait velocity 1): forward 0.310 m/s (0.308),
# sideways 0.108 / 0.109 (0.114 / 0.118: 5-8 % slower), turning 0.813 rad/s (0.827); the 2 cm board
# is not crossed, as in open loop. Units and meanings of every key: config/feedback.yaml.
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
  arm_pitch: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
  # arm angle roll of both arms from the fused roll deviation; positive gain: a tilt to the right moves the hands left
  arm_roll: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
  # leg angle pitch of both legs from the fused pitch deviation; positive gain: a forward tilt turns the legs forward (back towards the world vertical, feet under the trunk)
  hip_pitch: {kp: 0.3, kd: 0.02, dead_band: 0.0, limit: 0.1, smoothing: 0.0}
  # leg angle roll of both legs from the fused roll deviation; positive gain: a tilt to the right moves the feet right
  hip_roll: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
  # foot angle pitch of both feet from the fused pitch deviation; positive gain: a forward tilt presses the toes down
  ankle_pitch: {kp: 0.3, kd: 0.0, dead_band: 0.0, limit: 0.08, smoothing: 0.0}
  # foot angle roll of both feet from the fused roll deviation; positive gain: a tilt to the right presses the right edges down
  ankle_roll: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
  # foot angle pitch of the support foot only (times max(0, -sin t) of its leg phase); positive gain: a forward tilt presses its toes down
  support_foot_pitch: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
  # foot angle roll of the support foot only; positive gain: a tilt to the right presses its right edge down
  support_foot_roll: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
  # phase rate (24) times 1 + output, from phi sin(tau), the lateral deviation towards the swing leg; positive gain: falling towards the swing leg steps faster, leaning over the support foot slower. kp [1/rad], kd [s/rad], limit [1] <= 0.5
  step_timing: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
  # swing amplitude of (12), times gamma(t), from the fused pitch deviation; positive gain: a forward tilt lengthens the forward step
  step_sagittal: {kp: 0.5, kd: 0.0, dead_band: 0.0, limit: 0.1, smoothing: 0.0}
  # swing amplitude of (13), times -gamma(t), from the fused roll deviation; positive gain: a tilt to the right steps further right
  step_lateral: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
  # capture step: where the swinging leg's foot lands, from the fused pitch deviation, held from its touchdown through its support; positive gain: a forward tilt places the swing foot further forward
  capture_sagittal: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
  # capture step sideways, from the fused roll deviation, outwards only (a foot never steps across); positive gain: a tilt to the right places the right foot further right
  capture_lateral: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
