# The shipped set of the second robust stage (lab/studies/gait_robust/nimbro_op_sim_robust_b.yaml), tuned with every servo at
# compliance slope 32, the knees too: use it with the servo preset 'compliant' (config/servo.yaml),
# e.g. walk_probe --preset compliant, ~servo_preset:=compliant. config/nimbro_op_sim.yaml was this
# set until the robot's knees were made stiffer (lab/studies/gait_robust/nimbro_op_sim_robust_c.yaml).
# Gait parameters produced by tune_gait (scripts/tune_gait); gait_node loads this file as it is.
# spec: lab/studies/gait_robust/nimbro_op_sim_robust_b.yaml (sha256 50dd54c5b8d6), study 'nimbro_op_sim_robust_b' in sqlite:///tune/nimbro_op_sim_robust_b.db
# trials: 100 scored, 0 failed, 0 interrupted; best trial #74, score 0.1780; start config (trial #0) -0.7501
# scenarios (in-process backend): forward (12 s), backward_full (12 s), backward (10 s), left (10 s), right (10 s), turn_left (8 s), turn_right (8 s), curve (10 s), start_stop_full (16 s), push_forward_twice (12 s), push_backward_twice (12 s), push_left_twice (12 s), push_right_twice (12 s)
# date: 2026-12-22 03:35 UTC
# Values not listed in the spec's parameters come from its start_config; each value that differs
# from Table I (config/dynaped.yaml) says so.
C1: 0.117593    # tuned in [0.04, 0.12], start 0.08, Table I 0.02: halt leg extension: knee bend (the knee's 5.8 rad/s needs it)
C2: 0.0859259   # tuned in [0.04, 0.15], start 0.0928398, Table I 0.1: halt leg roll: stance width
C3: -0.00359233 # tuned in [-0.06, 0.08], start 0.03, Table I 0.02: halt leg pitch: trunk over the feet
C4: 0.03        # Table I
C5: 0           # Table I
C6: 0.00539357  # tuned in [0, 0.03], start 0.01, Table I 0.02: ground push of the support leg
C7: 0           # Table I
C8: 0.0430789   # tuned in [0.04, 0.16], start 0.0823785, Table I 0.3: step height
C9: 0.0150236   # tuned in [0, 0.08], start 0.0389393, Table I 0.12: step height per unit gait velocity
Ct0: 0          # Table I
Ct1: 1.80191    # tuned in [1.8, 2.9], start 2.20667, Table I 2.3876: swing stop timing
C10: 0.114473   # tuned in [0.05, 0.2], start 0.0849472, Table I 0.17: forward step length
C11: 0.0946985  # tuned in [0.04, 0.18], start 0.113472, Table I 0.12: backward step length
C12: 0.0759265  # tuned in [0.05, 0.2], start 0.0813373, Table I 0.1: sideways step length
C13: 0.0365062  # tuned in [0.02, 0.08], start 0.0380665, Table I 0.05: lateral leg spread while stepping sideways
C14: 0.015      # Table I
C15: 0.193903   # tuned in [0.1, 0.35], start 0.213548, Table I 0.2: turning step
C16: 0.05       # Table I
C17: 0.0319375  # tuned in [0.02, 0.07], start 0.0481771, Table I 0.035: lateral hip swing: moves the trunk over the support foot
C18: 0.0633787  # tuned in [-0.08, 0.12], start 0.0538438, Table I 0: lean walking forward
C19: 0.0697621  # tuned in [-0.08, 0.08], start -0.0253615, Table I 0: lean walking backward
C20: 0.0278161  # tuned in [-0.15, 0.05], start -0.0154288, Table I -0.07: lean walking forward and turning
C21: 3.5        # Table I
C22: 0.0085     # Table I
C23: 0.01       # Table I
C24: 0.009      # Table I
C25: 0.0986727  # tuned in [0.06, 0.11], start 0.0830144, Table I 0.09: step frequency
C26: 0.00436863 # tuned in [0, 0.02], start 0.00784546, Table I 0.008: step frequency per unit forward velocity
C27: 0          # Table I
nominal_period: 0.01 # Table I
Cs0: 3.1416     # not in Table I, engine default 3.1416
Cs1: 4.7124     # not in Table I, engine default 4.7124
Cs2: 0.08       # not in Table I, engine default 0.08
# cmd_vel [SI] of gait velocity 1 (gait_node divides cmd_vel by these)
max_velocity:
  x: 0.314914   # calibrated: the speed at gait velocity 1 (6 s after 2 s in place), measured with these values
  y: 0.120444   # calibrated: the speed at gait velocity 1 (6 s after 2 s in place), measured with these values
  phi: 0.845187 # calibrated: the speed at gait velocity 1 (6 s after 2 s in place), measured with these values
