# Known failure: sideways to the LEFT straight from the halt pose (no stepping in place first)
# falls within about 2 s (vy 0.08 m/s: at 2.2 s; 0.21 m/s: at 1.8 s), to the right. To the right
# from halt, and to the left after 2 s in place (left.yaml), the robot walks. Not in the tests.
duration: 10.0
commands:
  - {at: 0.0, vy: 0.08}
report: /tmp/omni_gait_scenarios/left_from_halt.json
