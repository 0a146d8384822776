# Turning on the spot, counter-clockwise, 0.5 rad/s for 30 s (goal: 0.5 rad/s, no fall).
duration: 32.0
commands:
  - {at: 0.0, walk_in_place: true}   # 2 s stepping in place first, as walk_probe does
  - {at: 2.0, wz: 0.5}
report: /tmp/omni_gait_scenarios/turn_left.json
