# Table I of Missura and Behnke (2013), verbatim: the gait parameters of the robot Dynaped.
# Units: eta-type values are leg extension [1]; angles [rad]; C22-C27 are per nominal control
# cycle T0 (nominal_period, not in Table I: this project's assumption of 100 Hz, see
# docs/equations.md, "Control Interface").
C1: 0.02        # Halt Position Leg Extension
C2: 0.1         # Halt Position Leg Roll Angle
C3: 0.02        # Halt Position Leg Pitch Angle
C4: 0.03        # Halt Position Foot Roll Angle
C5: 0           # Halt Position Foot Pitch Angle
C6: 0.02        # Constant Ground Push
C7: 0           # Proportional Ground Push
C8: 0.3         # Constant Step Height
C9: 0.12        # Proportional Step Height
Ct0: 0          # Swing Start Timing
Ct1: 2.3876     # Swing Stop Timing
C10: 0.17       # Sagittal Swing Amplitude Fwd
C11: 0.12       # Sagittal Swing Amplitude Bwd
C12: 0.1        # Lateral Swing Amplitude
C13: 0.05       # Lateral Swing Amplitude Offset
C14: 0.015      # Turning Lateral Swing Amplitude Offset
C15: 0.2        # Rotational Swing Amplitude
C16: 0.05       # Rotational Swing Amplitude Offset
C17: 0.035      # Lateral Hip Swing Amplitude
C18: 0          # Forward Lean
C19: 0          # Backward Lean
C20: -0.07      # Forward and Turning Lean
C21: 3.5        # Gait Velocity Limiting Norm p
C22: 0.0085     # Sagittal Acceleration
C23: 0.01       # Lateral Acceleration
C24: 0.009      # Rotational Acceleration
C25: 0.09       # Constant Step Frequency
C26: 0.008      # Sagittal Proportional Step Frequency
C27: 0          # Lateral Proportional Step Frequency
nominal_period: 0.01   # Nominal control cycle T0 [s] that C22-C27 are given for (not in Table I)
