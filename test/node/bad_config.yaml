# An invalid gait configuration for the bad start-up input test: C8 = 5 is out of range.
C1: 0.02
C8: 5.0
