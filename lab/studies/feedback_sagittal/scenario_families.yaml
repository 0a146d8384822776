# The sagittal feedback searches' pushes (NOTES.md), stepping in place from t = 12 s: one push per phase
# at six phases; feedback: the first search's (a cycle of 0.6375 s), feedback_knees: the shipped set's
# (0.1022 s apart, a sixth of its cycle rounded).
families:
  - dir: scenarios/feedback
    name: '{dir}_{phase}'
    about: 'feedback search (nimbro_op_sim_feedback_phases.yaml), stepping in place'
    t0: 12.0
    step: 0.10625
    tail: 5.0
    pushes:
      - {dir: forward, impulses: [2.8]}
      - {dir: backward, impulses: [2.6]}
  - dir: scenarios/feedback_knees
    name: '{dir}_{phase}'
    about: 'feedback search with the shipped set (nimbro_op_sim_feedback_knees.yaml), stepping in place'
    t0: 12.0
    step: 0.1022
    tail: 5.0
    pushes:
      - {dir: forward, impulses: [2.9]}
      - {dir: backward, impulses: [2.9]}
