# Feedback search (tune/nimbro_op_sim_feedback_phases.yaml): one forward push of 2.8 N s over 0.05 s while
# stepping in place at phase 0 of 6 of a cycle (t = 12.0000 s, after the reference is learned), as
# test/experiments/push_bisect.py --t0 12 pushes; the hand-picked gains survive 2.7 N s at their worst phase.
duration: 17.0000
commands:
  - {at: 0.0, walk_in_place: true}
pushes:
  - {at: 12.0000, link: base_link, impulse: [2.8, 0, 0], duration: 0.05}
