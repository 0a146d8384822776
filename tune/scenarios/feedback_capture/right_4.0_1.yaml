# Capture-step feedback search, all directions (tune/nimbro_op_sim_feedback_capture_all.yaml): one push
# right of 4.0 N s over 0.05 s while stepping in place at phase 1 of 6 of the shipped set's cycle
# (0.613 s; t = 12.1022 s, after the reference is learned), as test/experiments/push_bisect.py --t0 12 pushes
# (diagonals: a unit impulse at 45 degrees).
duration: 17.0000
commands:
  - {at: 0.0, walk_in_place: true}
pushes:
  - {at: 12.1022, link: base_link, impulse: [0, -4, 0], duration: 0.05}
