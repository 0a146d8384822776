# A curve: forward 0.2 m/s while turning 0.3 rad/s (radius 0.67 m), 30 s.
duration: 32.0
commands:
  - {at: 0.0, walk_in_place: true}   # 2 s stepping in place first, as walk_probe does
  - {at: 2.0, vx: 0.2, wz: 0.3}
report: /tmp/omni_gait_scenarios/curve.json
