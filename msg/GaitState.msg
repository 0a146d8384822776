# State of the gait engine after one control tick (published on gait_node/state).
Header header
uint8 HALTED=0
uint8 STARTING=1
uint8 WALKING=2
uint8 STOPPING=3
uint8 SUPPORT_DOUBLE=0
uint8 SUPPORT_RIGHT=1
uint8 SUPPORT_LEFT=2
uint8 motion_state          # HALTED, STARTING, WALKING or STOPPING
uint8 support_leg           # SUPPORT_DOUBLE (halted), SUPPORT_RIGHT (tau <= 0) or SUPPORT_LEFT
float64 tau                 # motion phase [rad], in [-pi, pi)
float64 vx                  # smoothed gait velocity V, sagittal [1], eqs. (21)-(23)
float64 vy                  # smoothed gait velocity V, lateral [1]
float64 vphi                # smoothed gait velocity V, rotational [1]
float64 blend               # start/stop blend of the pattern into the halt pose [0..1]
bool walk_in_place          # stepping on the spot requested while the command is zero
uint64 rejected_inputs      # commands refused so far (NaN, inf, absurd values)
# Balance feedback (include/omni_gait/feedback.h; off by default: feedback_status FEEDBACK_DISABLED
# and the corrections 0, after a fade of one step when it is switched off live; the measurements
# then keep the last imu sample's values, 0 if none came). Signs as docs/equations.md, "Frames and
# signs": x forward, y left, z up.
uint8 FEEDBACK_DISABLED=0
uint8 FEEDBACK_OK=1
uint8 FEEDBACK_NO_SIGNAL=2
uint8 feedback_status               # FEEDBACK_DISABLED, FEEDBACK_OK or FEEDBACK_NO_SIGNAL (no good imu sample)
float64 feedback_gate               # factor of every correction: fade in/out times the reference's readiness [0..1]
float64 fused_pitch                 # trunk fused pitch, filtered [rad]; positive: tilted forward
float64 fused_roll                  # trunk fused roll, filtered [rad]; positive: tilted to the right
float64 fused_pitch_rate            # [rad/s]
float64 fused_roll_rate             # [rad/s]
float64 reference_pitch             # the limit cycle's own fused pitch at this phase and velocity [rad]
float64 reference_roll              # [rad]
float64 reference_confidence        # the reference's confidence here [0..1]
float64 deviation_pitch             # fused_pitch - reference_pitch [rad]
float64 deviation_roll              # fused_roll - reference_roll [rad]
bool feedback_learning              # the reference learned from this tick's sample
uint64 feedback_dropouts            # losses of the imu signal while enabled
uint64 feedback_rejected_samples    # imu samples refused (non-finite, zero quaternion, upside down)
float64 correction_arm_pitch        # arm angle pitch offset [rad]; positive: hands back
float64 correction_arm_roll         # arm angle roll offset [rad]; positive: hands left
float64 correction_leg_pitch        # hip: leg angle pitch offset [rad]; positive: feet back
float64 correction_leg_roll         # hip: leg angle roll offset [rad]; positive: feet left
float64 correction_foot_pitch       # ankle: foot angle pitch offset [rad]; positive: toes down
float64 correction_foot_roll        # ankle: foot angle roll offset [rad]; positive: right edge down
float64 correction_support_foot_pitch  # the support foot's pitch offset [rad] (times its support weight)
float64 correction_support_foot_roll   # [rad]
float64 correction_phase_rate       # step timing: relative change of the phase rate [1]; positive: faster
float64 correction_step_sagittal    # step size: swing amplitude offset [rad]; positive: longer forward step
float64 correction_step_lateral     # step size: swing amplitude offset [rad]; positive: step further left
float64 correction_place_pitch_right  # capture step: right leg's amplitude (followed in swing, held through support; the leg angle gets it times (1 - gamma) / 2) pitch [rad]; positive: foot back
float64 correction_place_roll_right   # capture step: right leg angle roll offset [rad]; positive: foot left
float64 correction_place_pitch_left   # capture step: left leg angle pitch offset [rad]
float64 correction_place_roll_left    # capture step: left leg angle roll offset [rad]
