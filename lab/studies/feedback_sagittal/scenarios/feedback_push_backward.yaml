# Feedback search (lab/studies/feedback_sagittal/nimbro_op_sim_feedback.yaml): backward pushes of 2.6 N s while stepping in
# place, after the reference is learned (~10 s), at three phases 4.25 s apart. Open loop's
# worst backward phase survives 2.4 N s, the hand-picked gains' 2.5 N s (README "Feedback layer").
duration: 24.0
commands:
  - {at: 0.0, walk_in_place: true}
pushes:
  - {at: 12.0, link: base_link, impulse: [-2.6, 0, 0]}
  - {at: 16.25, link: base_link, impulse: [-2.6, 0, 0]}
  - {at: 20.5, link: base_link, impulse: [-2.6, 0, 0]}
