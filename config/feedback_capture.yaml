# Balance feedback with the capture step (beyond the paper; docs/feedback.md): the push set.
# tune_gait's best of three searches with the capture step (include/omni_gait/feedback.h: the swinging
# leg's foot placed from the fused angle deviation, held from touchdown through its support), for the
# shipped gait set on its servos: sagittal (lab/studies/feedback_capture/nimbro_op_sim_feedback_capture.yaml, #225), lateral on
# top (_capture_lateral.yaml, #162), then both at once (_capture_all.yaml, best trial #116 of 200: one
# push per phase at six phases, forward 3.8, backward 3.4, left and right 4.0 N s, the backward
# diagonals 3.6, and forward walking; records lab/studies/feedback_capture/records/). Load it to
# have it on, e.g.
#   walk_probe --config config/nimbro_op_sim.yaml --feedback config/feedback_capture.yaml ...
#   <rosparam command="load" ns="gait_node" file="$(find omni_gait)/config/feedback_capture.yaml"/>
# Measured with config/nimbro_op_sim.yaml in walk_probe (lab/experiments/push_bisect.py --t0 12
# --feedback config/feedback_capture.yaml [--walk 0.67,0,0]; the reference is learned in the first
# ~10 s): the worst push phase while stepping in place survives forward 3.6 N s (open loop 2.3,
# feedback_balance.yaml 3.2), backward 3.1 (2.3, 2.9), left 3.1 (2.6, 2.9), right 3.2 (2.5, 3.0);
# walking 0.2 m/s forward 3.4 (2.0, 3.0), backward 3.0 (1.9, 2.8), left 3.0 (2.4, 2.8), right 3.0
# (2.3, 2.9): above feedback_balance.yaml in all eight directions, in place and walking (docs/results.md), but
# not twice the open loop's. Units and meanings of every key: config/feedback.yaml.
feedback:
  enabled: true            # true: gait_node subscribes to imu (sensor_msgs/Imu) and corrects
  imu_timeout: 0.05         # [s] no good imu sample for longer than this: dropout, corrections fade out within one step
  angle_filter: 0.0         # [s] time constant of the fused angles' low-pass (0: none)
  rate_filter: 0.02         # [s] time constant of the fused angle rates' low-pass (0: none)
  learn_strides: 20.0       # [strides] time constant of learning the limit cycle's reference (0: frozen)
  learn_max_deviation: 0.1  # [rad] learning pauses while a fused angle deviates more than this
  ready_confidence: 0.5     # [1] corrections are in full once the reference's confidence here reaches this
  max_fade_time: 0.5        # [s] fades last one step (pi of motion phase), at most this
  correction_speed: 1.5659799120185016     # [rad/s] joint speed allowed beyond each joint's own pattern speed (still under its limit)
  min_transition: 0.5       # [s] shortest time over which a live change slews in
  # arm angle pitch of both arms from the fused pitch deviation; positive gain: a forward tilt moves the hands back (reaction torque pitches the trunk back, arm mass behind)
  arm_pitch: {kp: 0.8034775582095199, kd: 0.1408494815881111, dead_band: 0.0, limit: 0.2663600879879162, smoothing: 0.0}
  # arm angle roll of both arms from the fused roll deviation; positive gain: a tilt to the right moves the hands left
  arm_roll: {kp: 0.510858525912185, kd: 0.0, dead_band: 0.0, limit: 0.27800044365723386, smoothing: 0.0}
  # leg angle pitch of both legs from the fused pitch deviation; positive gain: a forward tilt turns the legs forward (back towards the world vertical, feet under the trunk)
  hip_pitch: {kp: 0.1501228242990931, kd: 0.05810899749268737, dead_band: 0.0, limit: 0.06237880393500059, smoothing: 0.0}
  # leg angle roll of both legs from the fused roll deviation; positive gain: a tilt to the right moves the feet right
  hip_roll: {kp: 0.039836285347543715, kd: 0.06744301012079797, dead_band: 0.0, limit: 0.09584384826130614, smoothing: 0.0}
  # foot angle pitch of both feet from the fused pitch deviation; positive gain: a forward tilt presses the toes down
  ankle_pitch: {kp: 0.6930707495867366, kd: 0.0, dead_band: 0.0, limit: 0.12798613227968827, smoothing: 0.0}
  # foot angle roll of both feet from the fused roll deviation; positive gain: a tilt to the right presses the right edges down
  ankle_roll: {kp: 0.08359765928922858, kd: 0.0, dead_band: 0.0, limit: 0.11987662145821622, smoothing: 0.0}
  # foot angle pitch of the support foot only (times max(0, -sin t) of its leg phase); positive gain: a forward tilt presses its toes down
  support_foot_pitch: {kp: 0.6197011373172666, kd: 0.0, dead_band: 0.0, limit: 0.1860076173897248, smoothing: 0.0}
  # foot angle roll of the support foot only; positive gain: a tilt to the right presses its right edge down
  support_foot_roll: {kp: 0.23143892130078852, kd: 0.0, dead_band: 0.0, limit: 0.06387314301471331, smoothing: 0.0}
  # phase rate (24) times 1 + output, from phi sin(tau), the lateral deviation towards the swing leg; positive gain: falling towards the swing leg steps faster, leaning over the support foot slower. kp [1/rad], kd [s/rad], limit [1] <= 0.5
  step_timing: {kp: 1.9319617603432524, kd: 0.011290211315601557, dead_band: 0.0, limit: 0.13718935890759162, smoothing: 0.0}
  # swing amplitude of (12), times gamma(t), from the fused pitch deviation; positive gain: a forward tilt lengthens the forward step
  step_sagittal: {kp: 0.31351121140522675, kd: 0.034416193848133866, dead_band: 0.0, limit: 0.08093730232822424, smoothing: 0.0}
  # swing amplitude of (13), times -gamma(t), from the fused roll deviation; positive gain: a tilt to the right steps further right
  step_lateral: {kp: 1.2327554225873278, kd: 0.0, dead_band: 0.0, limit: 0.02322098896278816, smoothing: 0.0}
  # capture step: where the swinging leg's foot lands, from the fused pitch deviation, held from its touchdown through its support; positive gain: a forward tilt places the swing foot further forward
  capture_sagittal: {kp: 0.34088860117148195, kd: 0.007253596764390545, dead_band: 0.0, limit: 0.38684364885353495, smoothing: 0.0}
  # capture step sideways, from the fused roll deviation, outwards only (a foot never steps across); positive gain: a tilt to the right places the right foot further right
  capture_lateral: {kp: 1.1296311035608524, kd: 0.29152997185049145, dead_band: 0.0, limit: 0.31409786483397323, smoothing: 0.0}
