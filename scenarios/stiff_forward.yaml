# Stiff servos (compliance slope 4, margin 0 on every servo: full torque 1.2 deg off target)
# against the default compliant ones (slope 32): forward at 0.25 m/s for 30 s.
duration: 32.0
servo: {compliance_slope: 4, compliance_margin: 0}
commands:
  - {at: 0.0, walk_in_place: true}   # 2 s stepping in place first, as walk_probe does
  - {at: 2.0, vx: 0.25}
report: /tmp/omni_gait_scenarios/stiff_forward.json
