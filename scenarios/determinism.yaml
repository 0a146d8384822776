# Determinism check (../test/scenarios/test_scenarios.py determinism): command changes, walking in place, a push and a
# stop within 6 s; two runs must give the same report.
duration: 6.0
commands:
  - {at: 0.0, vx: 0.2}
  - {at: 2.0, vy: 0.05, wz: 0.3}
  - {at: 3.5, walk_in_place: true}
  - {at: 5.0, vx: 0.0}
pushes:
  - {at: 4.0, link: base_link, impulse: [0.0, 1.0, 0.0]}
report: /tmp/omni_gait_scenarios/determinism.json
