# Capture-step feedback search (tune/nimbro_op_sim_feedback_capture.yaml): one push forward of 3.4 N s over
# 0.05 s while stepping in place at phase 2 of 6 of the shipped set's cycle (0.613 s; t = 12.2043 s, after the
# reference is learned), as test/experiments/push_bisect.py --t0 12 pushes. Open loop survives forward and
# backward 2.3 N s at their worst phase (issue 15's goal: twice that, 4.6); two sizes, since survival is
# not monotone in the impulse.
duration: 17.0000
commands:
  - {at: 0.0, walk_in_place: true}
pushes:
  - {at: 12.2043, link: base_link, impulse: [3.4, 0, 0], duration: 0.05}
