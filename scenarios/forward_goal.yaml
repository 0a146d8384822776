# The forward goal of issue 5: >= 0.25 m/s achieved for 60 s, no fall, heading drift < 10 deg.
# Commanded 0.27 m/s (90 % of the calibrated max_velocity/x, 0.299 m/s, config/nimbro_op_sim.yaml):
# the robot walks 0.267 m/s (forward.yaml, 0.25 commanded, gives 0.247 m/s; README "Walking in simulation").
duration: 62.0
commands:
  - {at: 0.0, walk_in_place: true}   # 2 s stepping in place first, as walk_probe does
  - {at: 2.0, vx: 0.27}
report: /tmp/omni_gait_scenarios/forward_goal.json
