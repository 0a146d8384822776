# Omnidirectional changes without stopping: forward, curve, sideways both ways, turning, backward.
duration: 26.0
commands:
  - {at: 0.0, walk_in_place: true}
  - {at: 1.0, vx: 0.25}
  - {at: 5.0, vx: 0.2, wz: 0.3}
  - {at: 9.0, vy: 0.08}
  - {at: 13.0, vy: -0.08}
  - {at: 17.0, wz: -0.5}
  - {at: 21.0, vx: -0.12}
report: /tmp/omni_gait_tune/omni_tour.json
