# SUPERSEDED: the shipped set of the first physics (QuickStep 20, friction anchors, ideal servo
# figures), kept for the old-against-new comparisons of the README (it falls in the honest physics).
# The shipped set is config/nimbro_op_sim.yaml.
# Gait parameters produced by tune_gait (scripts/tune_gait); gait_node loads this file as it is.
# spec: lab/studies/gait_first/nimbro_op_sim.yaml (sha256 72a2f5259397), study 'nimbro_op_sim_final' in sqlite:///tune/nimbro_op_sim.db
# trials: 165 scored, 0 failed, 2 interrupted; best trial #145, score 0.5533; start config (trial #0) 0.2862
# scenarios (in-process backend): forward (14 s), backward (14 s), left (12 s), right (12 s), turn_left (10 s), turn_right (10 s), curve (12 s), left_from_halt (10 s), right_from_halt (10 s), start_stop (25 s), start_stop_fast (20 s), omni_tour (26 s), push_forward (8 s), push_backward (8 s), push_left (8 s), push_right (8 s)
# date: 2026-12-14 01:22 UTC
# verified with the ros backend: #113 (score 0.5584) fell in push_forward; chosen: #145, the best that did not fall there
# Values not listed in the spec's parameters come from its start_config; each value that differs
# from Table I (config/dynaped.yaml) says so.
C1: 0.02        # Table I
C2: 0.0928398   # tuned in [0, 0.15], start 0.1, Table I 0.1: halt leg roll: stance width
C3: 0.00116874  # tuned in [-0.05, 0.08], start 0.02, Table I 0.02: halt leg pitch: trunk over the feet
C4: 0.03        # Table I
C5: 0           # Table I
C6: 0.0172905   # tuned in [0, 0.02], start 0.02, Table I 0.02: ground push of the support leg (at most C1 = 0.02)
C7: 0           # Table I
C8: 0.0823785   # tuned in [0.06, 0.18], start 0.12, Table I 0.3: step height
C9: 0.0389393   # tuned in [0, 0.1], start 0.048, Table I 0.12: step height per unit gait velocity
Ct0: 0          # Table I
Ct1: 2.20667    # tuned in [1.8, 2.9], start 2.3876, Table I 2.3876: swing stop timing
C10: 0.0849472  # tuned in [0.06, 0.2], start 0.12, Table I 0.17: forward step length
C11: 0.113472   # tuned in [0.04, 0.16], start 0.08, Table I 0.12: backward step length
C12: 0.0813373  # tuned in [0.05, 0.2], start 0.1, Table I 0.1: sideways step length
C13: 0.0380665  # tuned in [0.02, 0.08], start 0.05, Table I 0.05: lateral leg spread while stepping sideways
C14: 0.015      # Table I
C15: 0.213548   # tuned in [0.1, 0.35], start 0.2, Table I 0.2: turning step
C16: 0.05       # Table I
C17: 0.0481771  # tuned in [0.025, 0.055], start 0.04, Table I 0.035: lateral hip swing: moves the trunk over the support foot
C18: 0.0538438  # tuned in [-0.08, 0.08], start 0, Table I 0: lean walking forward
C19: -0.0253615 # tuned in [-0.08, 0.08], start 0, Table I 0: lean walking backward
C20: -0.0154288 # tuned in [-0.15, 0.02], start -0.07, Table I -0.07: lean walking forward and turning
C21: 3.5        # Table I
C22: 0.0085     # Table I
C23: 0.01       # Table I
C24: 0.009      # Table I
C25: 0.0830144  # tuned in [0.06, 0.1], start 0.0754, Table I 0.09: step frequency
C26: 0.00784546 # tuned in [0, 0.02], start 0.008, Table I 0.008: step frequency per unit forward velocity
C27: 0          # Table I
nominal_period: 0.01 # Table I
Cs0: 3.1416     # not in Table I, engine default 3.1416
Cs1: 4.7124     # not in Table I, engine default 4.7124
Cs2: 0.08       # not in Table I, engine default 0.08
# cmd_vel [SI] of gait velocity 1 (gait_node divides cmd_vel by these)
max_velocity:
  x: 0.292088   # calibrated: the speed at gait velocity 1 (6 s after 2 s in place), measured with these values
  y: 0.203834   # calibrated: the speed at gait velocity 1 (6 s after 2 s in place), measured with these values
  phi: 0.86766  # calibrated: the speed at gait velocity 1 (6 s after 2 s in place), measured with these values
