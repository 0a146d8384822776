# tune_gait spec of the shipped parameter set config/nimbro_op_sim.yaml: omnidirectional walking
# (forward, backward, sideways, turning, curves, starts and stops, pushes) of the simulated robot,
# compliant servos (slope 32), open loop. The 2 cm board is not among the scenarios: in the first
# search (lab/studies/gait_first/nimbro_op_sim_with_board.yaml, 135 trials) no trial crossed it, so it only added
# noise; this search starts from that study's 25 best trials (warm_start). Run from the repository
# root (after lab/studies/gait_first/nimbro_op_sim_with_board.yaml, for the warm start):
#   source scripts/env.sh && rosrun omni_gait tune_gait lab/studies/gait_first/nimbro_op_sim.yaml
# The start config is the hand-tuned set of issue 5 (lab/studies/gait_first/nimbro_op_sim_hand.yaml).
study: nimbro_op_sim_final
storage: nimbro_op_sim.db            # SQLite next to this file (git-ignored); or postgresql://...
start_config: nimbro_op_sim_hand.yaml
parameters:
  C2:  {low: 0.0, high: 0.15, why: "halt leg roll: stance width"}
  C3:  {low: -0.05, high: 0.08, why: "halt leg pitch: trunk over the feet"}
  C6:  {low: 0.0, high: 0.02, why: "ground push of the support leg (at most C1 = 0.02)"}
  C8:  {low: 0.06, high: 0.18, why: "step height"}
  C9:  {low: 0.0, high: 0.1, why: "step height per unit gait velocity"}
  Ct1: {low: 1.8, high: 2.9, why: "swing stop timing"}
  C10: {low: 0.06, high: 0.2, why: "forward step length"}
  C11: {low: 0.04, high: 0.16, why: "backward step length"}
  C12: {low: 0.05, high: 0.2, why: "sideways step length"}
  C13: {low: 0.02, high: 0.08, why: "lateral leg spread while stepping sideways"}
  C15: {low: 0.1, high: 0.35, why: "turning step"}
  C17: {low: 0.025, high: 0.055, why: "lateral hip swing: moves the trunk over the support foot"}
  C18: {low: -0.08, high: 0.08, why: "lean walking forward"}
  C19: {low: -0.08, high: 0.08, why: "lean walking backward"}
  C20: {low: -0.15, high: 0.02, why: "lean walking forward and turning"}
  C25: {low: 0.06, high: 0.1, why: "step frequency"}
  C26: {low: 0.0, high: 0.02, why: "step frequency per unit forward velocity"}
calibrate: [x, y, phi]               # per trial: max_velocity = its speed at gait velocity 1
notes:
  C8: "0.3 x 0.44 m legs lift the foot ~20 cm and throw the robot over (docs/equations.md, Feasibility facts)"
  C9: "scaled with C8"
  C10: "shorter steps at the higher step rate"
  C11: "0.12 falls backward within 3 s"
  C17: "window that walks every direction here"
  C25: "1.2 strides/s at 100 Hz"
scenarios:                           # the walking issue's scenario files, shortened
  - {file: ../../../scenarios/forward.yaml, duration: 14}
  - {file: ../../../scenarios/backward.yaml, duration: 14}
  - {file: ../../../scenarios/left.yaml, duration: 12}
  - {file: ../../../scenarios/right.yaml, duration: 12}
  - {file: ../../../scenarios/turn_left.yaml, duration: 10}
  - {file: ../../../scenarios/turn_right.yaml, duration: 10}
  - {file: ../../../scenarios/curve.yaml, duration: 12}
  - {file: ../../../scenarios/left_from_halt.yaml}
  - {file: ../../scenarios/right_from_halt.yaml}
  - {file: ../../../scenarios/start_stop.yaml, duration: 25}
  - {file: ../../scenarios/start_stop_fast.yaml}
  - {file: ../../scenarios/omni_tour.yaml}
  - {file: ../../../scenarios/push_forward.yaml}
  - {file: ../../../scenarios/push_backward.yaml}
  - {file: ../../../scenarios/push_left.yaml}
  - {file: ../../../scenarios/push_right.yaml}
objective: {speed: 1.0, overshoot: 0.5, fall: 3.0, tilt: 0.5, heading: 0.5}
trials: 165
warm_start: {study: nimbro_op_sim, storage: nimbro_op_sim_with_board.db, best: 25}
workers: 2
backend: in-process
seed: 1
verify: ros
output: nimbro_op_sim_out            # git-ignored; the result is copied to config/nimbro_op_sim.yaml
