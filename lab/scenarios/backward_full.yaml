# Backward at full gait velocity (the command beyond max_velocity/x is bounded to V~x = -1 by the
# p-norm bound (20)): the honest-physics issue's goal "backward at full gait velocity without a fall".
duration: 12.0
commands:
  - {at: 0.0, walk_in_place: true}
  - {at: 2.0, vx: -1.0}
