# Stiff servos (slope 4, margin 0), walking in place; at 4 s a 1.5 N s push to the left.
duration: 8.0
servo: {compliance_slope: 4, compliance_margin: 0}
commands:
  - {at: 0.0, walk_in_place: true}
pushes:
  - {at: 4.0, link: base_link, impulse: [0.0, 1.5, 0.0]}
report: /tmp/omni_gait_scenarios/stiff_push_left.json
