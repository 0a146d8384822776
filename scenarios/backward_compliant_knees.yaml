# Backward at 0.12 m/s for 30 s with every leg servo at the paper's compliance slope 32, the knees
# too (config/servo.yaml's preset `compliant`; the robot's knees are at slope 8 by default). With
# compliant knees the robot steps in place instead: the knees' sag under the support load cancels
# the backward step (README "Walking in simulation").
duration: 32.0
servo: {preset: compliant}
commands:
  - {at: 0.0, walk_in_place: true}   # 2 s stepping in place first, as walk_probe does
  - {at: 2.0, vx: -0.12}
report: /tmp/omni_gait_scenarios/backward_compliant_knees.json
