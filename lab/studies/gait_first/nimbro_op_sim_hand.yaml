# Gait parameters with which the simulated NimbRo-OP-like robot (urdf/omni_gait.urdf, compliant
# servos at slope 32, config/servo.yaml) walks open loop in every direction. Table I of the paper
# (config/dynaped.yaml) was tuned for the robot Dynaped; in this simulator it falls within 2 s even
# stepping in place. Every value not listed here is Table I's; each listed value says why it differs.
# Found by hand with walk_probe (src/tools/walk_probe.cpp) in issue 5, before walk_probe used the
# URDF's joint limits as gait_node does; the start config of tune_gait's search
# (lab/studies/gait_first/nimbro_op_sim.yaml), whose result is config/nimbro_op_sim.yaml.
C8: 0.12        # Constant Step Height (Table I 0.3): 0.3 x 0.44 m legs lifts the foot ~20 cm and throws the robot over; docs/equations.md, "Feasibility facts"
C9: 0.048       # Proportional Step Height (Table I 0.12): scaled with C8 (0.4 x C8, as in Table I)
C10: 0.12       # Sagittal Swing Amplitude Fwd (Table I 0.17): shorter steps at the higher step rate below
C11: 0.08       # Sagittal Swing Amplitude Bwd (Table I 0.12): 0.12 falls backward within 3 s
C17: 0.04       # Lateral Hip Swing Amplitude (Table I 0.035): middle of the window that walks every direction here (0.035-0.045); 0.05 falls stepping right
C25: 0.0754     # Constant Step Frequency (Table I 0.09): 1.2 strides/s at 100 Hz, the rate of the team's later public configurations
# cmd_vel [SI] of gait velocity 1, calibrated with walk_probe at V~ = 1 per axis (README): forward
# 0.331 m/s (backward -0.237), sideways 0.215 / -0.214 m/s, turning 0.767 / -0.765 rad/s. gait_node
# divides cmd_vel by these (its defaults 0.3, 0.1, 0.8 are Table I-era guesses).
max_velocity:
  x: 0.33         # [m/s] forward at V~x = 1 (backward reaches 0.237 m/s at V~x = -1: C11 < C10)
  y: 0.21         # [m/s]
  phi: 0.76       # [rad/s]
