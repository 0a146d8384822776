# The capture-step searches' pushes (NOTES.md): stepping in place, one push per phase at six phases of
# the shipped set's 0.613 s cycle, from t = 12 s (after the reference is learned), as
# lab/experiments/push_bisect.py --t0 12 pushes. Two sizes per direction: survival is not monotone in the impulse.
families:
  - dir: scenarios/feedback_capture
    name: '{dir}_{impulse}_{phase}'
    about: 'capture-step feedback searches (nimbro_op_sim_feedback_capture*.yaml), stepping in place'
    t0: 12.0
    step: 0.10216666666666667   # a sixth of the 0.613 s cycle [s]
    duration: 17.0
    pushes:
      - {dir: forward, impulses: [3.4, 3.8, 4.6]}
      - {dir: backward, impulses: [3.4, 4.6]}
      - {dir: left, impulses: [3.6, 4.0, 5.2]}
      - {dir: right, impulses: [3.6, 4.0, 5.2]}
      - {dir: backward_left, impulses: [3.6], phases: [0, 2, 4]}
      - {dir: backward_right, impulses: [3.6], phases: [1, 3, 5]}
