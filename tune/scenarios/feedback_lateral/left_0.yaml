# Lateral feedback search (tune/nimbro_op_sim_feedback_lateral.yaml): one push to the left of 2.9 N s over
# 0.05 s while stepping in place at phase 0 of 6 of the shipped set's cycle (0.613 s; t = 12.0000 s, after the
# reference is learned), as test/experiments/push_bisect.py --t0 12 pushes; open loop survives left 2.6 N s
# at its worst phase, config/feedback_sagittal.yaml (no lateral action) 2.6 N s.
duration: 17.0000
commands:
  - {at: 0.0, walk_in_place: true}
pushes:
  - {at: 12.0000, link: base_link, impulse: [0, 2.9, 0], duration: 0.05}
