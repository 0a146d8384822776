# The push-envelope searches' pushes (NOTES.md), stepping in place from t = 12 s (after the reference is
# learned): one push per phase at six phases of the shipped set's 0.613 s cycle (feedback_push), or six
# pushes in one run, five cycles and a sixth apart, one per sixth of the step (feedback_push_multi).
families:
  - dir: scenarios/feedback_push
    name: '{dir}_{phase}'
    about: 'push-envelope feedback search (nimbro_op_sim_feedback_push.yaml), stepping in place'
    t0: 12.0
    step: 0.10216666666666667   # a sixth of the 0.613 s cycle [s]
    tail: 5.0
    pushes:
      - {dir: forward, impulses: [3.8]}
      - {dir: backward, impulses: [3.8]}
  - dir: scenarios/feedback_push_multi
    name: '{dir}_{impulse}'
    about: 'push-envelope feedback searches (nimbro_op_sim_feedback_push_c.yaml, _push_lateral.yaml): six pushes a run'
    t0: 12.0
    spacing: 3.1671666666666667   # five cycles and a sixth of the 0.613 s cycle [s]
    tail: 2.5
    pushes:
      - {dir: forward, impulses: [3.4, 4.0]}
      - {dir: backward, impulses: [2.9, 3.4]}
      - {dir: left, impulses: [3.2, 3.8]}
      - {dir: right, impulses: [3.2, 3.8]}
