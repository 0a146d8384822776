# The lateral feedback search's pushes (NOTES.md), stepping in place from t = 12 s: one push per phase
# at six phases, 0.1022 s apart (a sixth of the cycle, rounded).
families:
  - dir: scenarios/feedback_lateral
    name: '{dir}_{phase}'
    about: 'lateral feedback search (nimbro_op_sim_feedback_lateral.yaml), stepping in place'
    t0: 12.0
    step: 0.1022
    tail: 5.0
    pushes:
      - {dir: left, impulses: [2.9]}
      - {dir: right, impulses: [2.9]}
