# Balance feedback, sagittal and lateral (beyond the paper; docs/feedback.md): the general set.
# test/fixtures/feedback_sagittal.yaml's sagittal gains as they are, and the lateral gains tune_gait found on
# top of them for the shipped gait set on its servos (lab/studies/feedback_lateral/nimbro_op_sim_feedback_lateral.yaml, best
# trial #148 of 150: one push of 2.9 N s per phase to the left and to the right, six phases, forward
# and sideways walking; records lab/studies/feedback_lateral/records/): hip roll (PD), ankle
# roll, the support foot's roll, the lateral step size, the step timing and arm roll from the fused
# roll deviation. config/feedback.yaml, the default, is this set switched off (enabled false; every other
# value the same, tested); load this one to have it on from the start, e.g.
#   walk_probe --config config/nimbro_op_sim.yaml --feedback config/feedback_balance.yaml ...
#   <rosparam command="load" ns="gait_node" file="$(find omni_gait)/config/feedback_balance.yaml"/>
# Measured with config/nimbro_op_sim.yaml in walk_probe (lab/experiments/push_bisect.py --t0 12
# --feedback config/feedback_balance.yaml; the reference is learned in the first ~10 s): the worst push
# phase while stepping in place survives forward 3.2 N s (open loop 2.3), backward 2.9 (2.3), left 2.9
# (2.6), right 3.0 (2.5); walking 0.2 m/s forward 3.0 (2.0), backward 2.8 (1.9), left 2.8 (2.4),
# right 2.9 (2.3); flat ground (20 s at gait velocity 1) within 1 % of open loop but turning (0.592 /
# -0.579 rad/s against 0.510 / -0.580). Units and meanings of every key: config/feedback.yaml.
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
