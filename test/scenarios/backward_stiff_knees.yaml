# Backward at 0.12 m/s for 30 s with the knees' servos stiffer (config/servo.yaml's preset
# stiff_knees: compliance slope 8 on the knees, 32 everywhere else), the shipped gait set unchanged.
# With every servo at slope 32 (backward.yaml) the robot steps in place: the knees' sag under the
# support load cancels the backward step (README "Walking in simulation").
duration: 32.0
servo: {preset: stiff_knees}
commands:
  - {at: 0.0, walk_in_place: true}   # 2 s stepping in place first, as walk_probe does
  - {at: 2.0, vx: -0.12}
report: /tmp/omni_gait_scenarios/backward_stiff_knees.json
