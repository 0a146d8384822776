# Capture-step feedback search, lateral (tune/nimbro_op_sim_feedback_capture_lateral.yaml): one push to the
# left of 5.2 N s over 0.05 s while stepping in place at phase 0 of 6 of the shipped set's cycle (0.613 s;
# t = 12.0000 s, after the reference is learned), as test/experiments/push_bisect.py --t0 12 pushes. Open loop
# survives left 2.6 and right 2.5 N s at their worst phase (issue 15's goal: twice that, 5.2 and 5.0); two
# sizes, since survival is not monotone in the impulse.
duration: 17.0000
commands:
  - {at: 0.0, walk_in_place: true}
pushes:
  - {at: 12.0000, link: base_link, impulse: [0, 5.2, 0], duration: 0.05}
