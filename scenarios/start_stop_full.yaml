# Starts and stops at full gait velocity with 1 s stops (a command beyond max_velocity/x is bounded
# to V~x = 1): 4 cycles of 3 s forward and 1 s zero command.
duration: 16.0
commands:
  - {at: 0.0, vx: 1.0}
  - {at: 3.0, vx: 0.0}
  - {at: 4.0, vx: 1.0}
  - {at: 7.0, vx: 0.0}
  - {at: 8.0, vx: 1.0}
  - {at: 11.0, vx: 0.0}
  - {at: 12.0, vx: 1.0}
  - {at: 15.0, vx: 0.0}
