# Gait parameters produced by tune_gait (scripts/tune_gait); gait_node loads this file as it is.
# spec: lab/studies/gait_robust/nimbro_op_sim_robust_c.yaml (sha256 f27ec0cdec7e), study 'nimbro_op_sim_robust_c' in sqlite:///tune/nimbro_op_sim_robust_c.db
# trials: 220 scored, 0 failed, 0 interrupted; best trial #202, score 0.3739; start config (trial #0) -1.6020
# scenarios (in-process backend): forward (12 s), backward_full (12 s), backward (10 s), left (10 s), right (10 s), turn_left (8 s), turn_right (8 s), curve (10 s), start_stop_full (16 s), push_forward_twice (12 s), push_backward_twice (12 s), push_left_twice (12 s), push_right_twice (12 s)
# date: 2026-12-22 14:47 UTC
# chosen #202: the best without a fall whose calibrated max_velocity reaches min_max_velocity (x >= 0.25, y >= 0.08, phi >= 0.5); the top score #147 (0.4329) reaches only x 0.200, y 0.129, phi 0.857
# Values not listed in the spec's parameters come from its start_config; each value that differs
# from Table I (config/dynaped.yaml) says so.
C1: 0.134529    # tuned in [0.04, 0.15], start 0.117593, Table I 0.02: halt leg extension: knee bend (the knee's 5.8 rad/s needs it)
C2: 0.0439559   # tuned in [0.04, 0.15], start 0.0859259, Table I 0.1: halt leg roll: stance width
C3: -0.0536336  # tuned in [-0.06, 0.08], start -0.00359233, Table I 0.02: halt leg pitch: trunk over the feet
C4: 0.03        # Table I
C5: 0           # Table I
C6: 0.00430203  # tuned in [0, 0.03], start 0.00539357, Table I 0.02: ground push of the support leg
C7: 0           # Table I
C8: 0.0713517   # tuned in [0.04, 0.16], start 0.0430789, Table I 0.3: step height
C9: 0.0172212   # tuned in [0, 0.08], start 0.0150236, Table I 0.12: step height per unit gait velocity
Ct0: 0          # Table I
Ct1: 1.57409    # tuned in [1.5, 2.9], start 1.80191, Table I 2.3876: swing stop timing
C10: 0.098743   # tuned in [0.05, 0.2], start 0.114473, Table I 0.17: forward step length
C11: 0.0872615  # tuned in [0.04, 0.18], start 0.0946985, Table I 0.12: backward step length
C12: 0.0779643  # tuned in [0.05, 0.2], start 0.0759265, Table I 0.1: sideways step length
C13: 0.0723404  # tuned in [0.02, 0.08], start 0.0365062, Table I 0.05: lateral leg spread while stepping sideways
C14: 0.015      # Table I
C15: 0.149634   # tuned in [0.1, 0.35], start 0.193903, Table I 0.2: turning step
C16: 0.05       # Table I
C17: 0.0422751  # tuned in [0.02, 0.07], start 0.0319375, Table I 0.035: lateral hip swing: moves the trunk over the support foot
C18: 0.00413726 # tuned in [-0.08, 0.12], start 0.0633787, Table I 0: lean walking forward
C19: -0.0233577 # tuned in [-0.08, 0.08], start 0.0697621, Table I 0: lean walking backward
C20: -0.00711391 # tuned in [-0.15, 0.05], start 0.0278161, Table I -0.07: lean walking forward and turning
C21: 3.5        # Table I
C22: 0.0085     # Table I
C23: 0.01       # Table I
C24: 0.009      # Table I
C25: 0.10246    # tuned in [0.06, 0.11], start 0.0986727, Table I 0.09: step frequency
C26: 0.00605375 # tuned in [0, 0.02], start 0.00436863, Table I 0.008: step frequency per unit forward velocity
C27: 0          # Table I
nominal_period: 0.01 # Table I
Cs0: 3.1416     # not in Table I, engine default 3.1416
Cs1: 4.7124     # not in Table I, engine default 4.7124
Cs2: 0.08       # not in Table I, engine default 0.08
# cmd_vel [SI] of gait velocity 1 (gait_node divides cmd_vel by these)
max_velocity:
  x: 0.29856    # calibrated: the speed at gait velocity 1 (6 s after 2 s in place), measured with these values
  y: 0.198672   # calibrated: the speed at gait velocity 1 (6 s after 2 s in place), measured with these values
  phi: 0.599929 # calibrated: the speed at gait velocity 1 (6 s after 2 s in place), measured with these values
