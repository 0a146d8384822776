# Forward at 0.25 m/s for 60 s (issue 5 goal: >= 0.25 m/s for 60 s, no fall, heading drift < 10 deg).
# 0.25 m/s is 84 % of max_velocity/x (0.299 m/s, config/nimbro_op_sim.yaml).
duration: 62.0
commands:
  - {at: 0.0, walk_in_place: true}   # 2 s stepping in place first, as walk_probe does
  - {at: 2.0, vx: 0.25}
report: /tmp/omni_gait_scenarios/forward.json
