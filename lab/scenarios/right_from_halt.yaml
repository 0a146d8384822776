# Sideways right straight from the halt pose at 0.08 m/s (mirror of scenarios/left_from_halt.yaml).
duration: 10.0
commands:
  - {at: 0.0, vy: -0.08}
report: /tmp/omni_gait_tune/right_from_halt.json
