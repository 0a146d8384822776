# Push-envelope feedback search (tune/nimbro_op_sim_feedback_push_c.yaml, _push_lateral.yaml): six pushes
# backward of 2.9 N s over 0.05 s at base_link while stepping in place, the first at t = 12 s (after the
# reference is learned), then every five cycles and a sixth of the shipped set's cycle (0.613 s), so
# one per sixth of the step (the phases of push_bisect.py --t0 12, unless the feedback has moved the
# phase); a fall ends the run, so the fall time counts the pushes survived. Open loop survives forward
# and backward 2.3 N s at its worst phase, left 2.6, right 2.5 (issue 15's goal: twice that).
duration: 30.3358
commands:
  - {at: 0.0, walk_in_place: true}
pushes:
  - {at: 12.0000, link: base_link, impulse: [-2.9, 0, 0], duration: 0.05}
  - {at: 15.1672, link: base_link, impulse: [-2.9, 0, 0], duration: 0.05}
  - {at: 18.3343, link: base_link, impulse: [-2.9, 0, 0], duration: 0.05}
  - {at: 21.5015, link: base_link, impulse: [-2.9, 0, 0], duration: 0.05}
  - {at: 24.6687, link: base_link, impulse: [-2.9, 0, 0], duration: 0.05}
  - {at: 27.8358, link: base_link, impulse: [-2.9, 0, 0], duration: 0.05}
