# Balance feedback layer (beyond the paper; include/omni_gait/feedback.h, docs/feedback.md).
# OFF: enabled false - the gait is the open-loop engine, bit for bit, whatever the
# gains (test FeedbackBitIdentity.TheShippedFileIsTheEngineWithoutFeedback). The gains are the ones
# tune_gait found, config/feedback_balance.yaml's (the general set, sagittal and lateral; how they were
# found and what they buy: that file's header and docs/results.md), so that switching this one value on
# turns the tuned feedback on, live:
#   rosparam set /gait_node/feedback/enabled true
# (learning the limit cycle's reference first: the corrections come in over the first ~10 s of
# walking). Every value but enabled equals feedback_balance.yaml's
# (test FeedbackConfig.ShippedYamlIsOffWithTheBalanceSetsGainsAndListsEveryParameter).
#
# Load it into gait_node's private namespace (~feedback/...), e.g. in a launch file:
#   <rosparam command="load" file="$(find omni_gait)/config/feedback.yaml"/>
# or give it to walk_probe --feedback FILE. Every value changes live (rosparam set
# /gait_node/feedback/arm_pitch/kp 0.5): validated as a whole (one error line naming the key and its
# range; the last valid set stays), then slewed in over max(min_transition, change / rate).
#
# Each corrective action is a PD controller on the deviation e of the trunk's fused angles (fused
# pitch theta: positive forward; fused roll phi: positive to the right; Allgeuer and Behnke 2015)
# from the learned limit cycle:  y = lowpass(clamp(kp deadband(e) + kd de/dt, -limit, limit))
#   kp        proportional gain [rad per rad] (step_timing: [1 per rad]), range [-20, 20]
#   kd        derivative gain [rad per rad/s = s] (step_timing: [s per rad]), range [-2, 2]
#   dead_band deviation the P term ignores (subtracted, continuous) [rad], [0, 0.5]
#   limit     saturation of the output [rad] (step_timing: [1]); 0 = the action is off, [0, 0.5]
#   smoothing time constant of the output's first-order low-pass [s]; 0 = none, [0, 1]
# A positive gain is each action's righting sense (signs: docs/equations.md, "Frames and signs";
# feedback.h).
feedback:
  enabled: false            # true: gait_node subscribes to imu (sensor_msgs/Imu) and corrects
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
  arm_pitch: {kp: 1.1012783486846929, kd: 0.0, dead_band: 0.0, limit: 0.2804927765131169, smoothing: 0.0}
  # arm angle roll of both arms from the fused roll deviation; positive gain: a tilt to the right moves the hands left
  arm_roll: {kp: 1.2774059468442736, kd: 0.0, dead_band: 0.0, limit: 0.19661714731428864, smoothing: 0.0}
  # leg angle pitch of both legs from the fused pitch deviation; positive gain: a forward tilt turns the legs forward (back towards the world vertical, feet under the trunk)
  hip_pitch: {kp: 0.017273296057538554, kd: 0.07253939901784794, dead_band: 0.0, limit: 0.008753322929294455, smoothing: 0.0}
  # leg angle roll of both legs from the fused roll deviation; positive gain: a tilt to the right moves the feet right
  hip_roll: {kp: 0.10937654356147804, kd: 0.07001062736850447, dead_band: 0.0, limit: 0.12976968757033724, smoothing: 0.0}
  # foot angle pitch of both feet from the fused pitch deviation; positive gain: a forward tilt presses the toes down
  ankle_pitch: {kp: 0.2690054164428729, kd: 0.0, dead_band: 0.0, limit: 0.11470787189991286, smoothing: 0.0}
  # foot angle roll of both feet from the fused roll deviation; positive gain: a tilt to the right presses the right edges down
  ankle_roll: {kp: 0.5867937429637301, kd: 0.0, dead_band: 0.0, limit: 0.09559556737122869, smoothing: 0.0}
  # foot angle pitch of the support foot only (times max(0, -sin t) of its leg phase); positive gain: a forward tilt presses its toes down
  support_foot_pitch: {kp: 0.6309010519079268, kd: 0.0, dead_band: 0.0, limit: 0.09605161410361385, smoothing: 0.0}
  # foot angle roll of the support foot only; positive gain: a tilt to the right presses its right edge down
  support_foot_roll: {kp: 0.45908416907587357, kd: 0.0, dead_band: 0.0, limit: 0.006770681309884731, smoothing: 0.0}
  # phase rate (24) times 1 + output, from phi sin(tau), the lateral deviation towards the swing leg; positive gain: falling towards the swing leg steps faster, leaning over the support foot slower. kp [1/rad], kd [s/rad], limit [1] <= 0.5
  step_timing: {kp: 0.7549553556979658, kd: 0.0, dead_band: 0.0, limit: 0.03118799227259563, smoothing: 0.0}
  # swing amplitude of (12), times gamma(t), from the fused pitch deviation; positive gain: a forward tilt lengthens the forward step
  step_sagittal: {kp: 1.138248579526586, kd: 0.0, dead_band: 0.0, limit: 0.08992344585598859, smoothing: 0.0}
  # swing amplitude of (13), times -gamma(t), from the fused roll deviation; positive gain: a tilt to the right steps further right
  step_lateral: {kp: 1.3305342465203962, kd: 0.0, dead_band: 0.0, limit: 0.03551208662902294, smoothing: 0.0}
  # capture step: where the swinging leg's foot lands, from the fused pitch deviation, held from its touchdown through its support; positive gain: a forward tilt places the swing foot further forward
  capture_sagittal: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
  # capture step sideways, from the fused roll deviation, outwards only (a foot never steps across); positive gain: a tilt to the right places the right foot further right
  capture_lateral: {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}
