# Start/stop at 0.3 m/s (91 % of max_velocity/x): 3 s walking, 2 s standing, 4 cycles.
duration: 20.0
commands:
  - {at: 0.0, vx: 0.3}
  - {at: 3.0, vx: 0.0}
  - {at: 5.0, vx: 0.3}
  - {at: 8.0, vx: 0.0}
  - {at: 10.0, vx: 0.3}
  - {at: 13.0, vx: 0.0}
  - {at: 15.0, vx: 0.3}
  - {at: 18.0, vx: 0.0}
report: /tmp/omni_gait_tune/start_stop_fast.json
