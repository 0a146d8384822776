# Sideways to the right at 0.08 m/s for 30 s (goal: 0.08 m/s, no fall).
duration: 32.0
commands:
  - {at: 0.0, walk_in_place: true}   # 2 s stepping in place first, as walk_probe does
  - {at: 2.0, vy: -0.08}
report: /tmp/omni_gait_scenarios/right.json
