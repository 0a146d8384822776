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
