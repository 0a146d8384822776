# Gait parameters produced by tune_gait (scripts/tune_gait); gait_node loads this file as it is.
# spec: lab/studies/gait_robust/nimbro_op_sim_robust_d.yaml (sha256 09e4e9182d30), study 'nimbro_op_sim_robust_d' in sqlite:///tune/nimbro_op_sim_robust_d.db
# trials: 40 scored, 0 failed, 0 interrupted; best trial #29, score 0.4538; start config (trial #0) 0.3790
# scenarios (in-process backend): forward (12 s), backward_full (12 s), backward (10 s), left (10 s), right (10 s), turn_left (8 s), turn_right (8 s), curve (10 s), start_stop_full (16 s), push_forward_twice (12 s), push_backward_twice (12 s), push_left_twice (12 s), push_right_twice (12 s)
# date: 2026-12-22 15:31 UTC
# Values not listed in the spec's parameters come from its start_config; each value that differs
# from Table I (config/dynaped.yaml) says so.
# The start config is stage c's pick (trial #202 of lab/studies/gait_robust/nimbro_op_sim_robust_c.yaml, 220 trials, 18
# parameters; lab/studies/gait_robust/nimbro_op_sim_robust_c_pick.yaml has each value's range there): this stage tuned
# only C11 and C19, the rest is stage c's, at the 6 significant digits stage c's best.yaml had.
C1: 0.134529    # Table I 0.02
C2: 0.0439559   # Table I 0.1
C3: -0.0536336  # Table I 0.02
C4: 0.03        # Table I
C5: 0           # Table I
C6: 0.00430203  # Table I 0.02
C7: 0           # Table I
C8: 0.0713517   # Table I 0.3
C9: 0.0172212   # Table I 0.12
Ct0: 0          # Table I
Ct1: 1.57409    # Table I 2.3876
C10: 0.098743   # Table I 0.17
C11: 0.125027   # tuned in [0.04, 0.18], start 0.0872615, Table I 0.12: backward step length
C12: 0.0779643  # Table I 0.1
C13: 0.0723404  # Table I 0.05
C14: 0.015      # Table I
C15: 0.149634   # Table I 0.2
C16: 0.05       # Table I
C17: 0.0422751  # Table I 0.035
C18: 0.00413726 # Table I 0
C19: -0.0296613 # tuned in [-0.08, 0.08], start -0.0233577, Table I 0: lean walking backward
C20: -0.00711391 # Table I -0.07
C21: 3.5        # Table I
C22: 0.0085     # Table I
C23: 0.01       # Table I
C24: 0.009      # Table I
C25: 0.10246    # Table I 0.09
C26: 0.00605375 # Table I 0.008
C27: 0          # Table I
nominal_period: 0.01 # Table I
Cs0: 3.1416     # not in Table I, engine default 3.1416
Cs1: 4.7124     # not in Table I, engine default 4.7124
Cs2: 0.08       # not in Table I, engine default 0.08
# cmd_vel [SI] of gait velocity 1 (gait_node divides cmd_vel by these)
max_velocity:
  x: 0.298648   # calibrated: the speed at gait velocity 1 (6 s after 2 s in place), measured with these values
  y: 0.199013   # calibrated: the speed at gait velocity 1 (6 s after 2 s in place), measured with these values
  phi: 0.661462 # calibrated: the speed at gait velocity 1 (6 s after 2 s in place), measured with these values
