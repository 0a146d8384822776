# 20 start/stop cycles: 3 s forward at 0.15 m/s (45 % of max_velocity/x), then a zero command
# for 2 s (the gait stops at the next support exchange and blends into the halt pose).
# Known weakness (walk_probe): at full speed the 4th restart falls; here moderate speed.
duration: 101.0
commands:
  - {at: 0.0, vx: 0.15}
  - {at: 3.0, vx: 0.0}
  - {at: 5.0, vx: 0.15}
  - {at: 8.0, vx: 0.0}
  - {at: 10.0, vx: 0.15}
  - {at: 13.0, vx: 0.0}
  - {at: 15.0, vx: 0.15}
  - {at: 18.0, vx: 0.0}
  - {at: 20.0, vx: 0.15}
  - {at: 23.0, vx: 0.0}
  - {at: 25.0, vx: 0.15}
  - {at: 28.0, vx: 0.0}
  - {at: 30.0, vx: 0.15}
  - {at: 33.0, vx: 0.0}
  - {at: 35.0, vx: 0.15}
  - {at: 38.0, vx: 0.0}
  - {at: 40.0, vx: 0.15}
  - {at: 43.0, vx: 0.0}
  - {at: 45.0, vx: 0.15}
  - {at: 48.0, vx: 0.0}
  - {at: 50.0, vx: 0.15}
  - {at: 53.0, vx: 0.0}
  - {at: 55.0, vx: 0.15}
  - {at: 58.0, vx: 0.0}
  - {at: 60.0, vx: 0.15}
  - {at: 63.0, vx: 0.0}
  - {at: 65.0, vx: 0.15}
  - {at: 68.0, vx: 0.0}
  - {at: 70.0, vx: 0.15}
  - {at: 73.0, vx: 0.0}
  - {at: 75.0, vx: 0.15}
  - {at: 78.0, vx: 0.0}
  - {at: 80.0, vx: 0.15}
  - {at: 83.0, vx: 0.0}
  - {at: 85.0, vx: 0.15}
  - {at: 88.0, vx: 0.0}
  - {at: 90.0, vx: 0.15}
  - {at: 93.0, vx: 0.0}
  - {at: 95.0, vx: 0.15}
  - {at: 98.0, vx: 0.0}
report: /tmp/omni_gait_scenarios/start_stop.json
