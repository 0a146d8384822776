# Feedback search with the shipped set (tune/nimbro_op_sim_feedback_knees.yaml): one forward push of 2.9 N s
# over 0.05 s while stepping in place at phase 5 of 6 of its cycle (0.613 s; t = 12.5110 s, after the reference
# is learned), as test/experiments/push_bisect.py --t0 12 pushes; open loop survives forward 2.3 N s at its worst
# phase, the hand-picked gains (tune/feedback_hand_picked.yaml) 2.7 N s.
duration: 17.5110
commands:
  - {at: 0.0, walk_in_place: true}
pushes:
  - {at: 12.5110, link: base_link, impulse: [2.9, 0, 0], duration: 0.05}
