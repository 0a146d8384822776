# Walking forward at 0.2 m/s for 30 s (after 2 s stepping in place) on a 3 degree slope, downhill: the floor falls ahead
# (floor_tilt_y 0.05235987755982988 rad: the gravity turned in the floor's frame, config/sim.yaml; the IMU
# measures against gravity, so it sees the slope).
duration: 32.0
sim: {floor_tilt_y: 0.05235987755982988}
commands:
  - {at: 0.0, walk_in_place: true}
  - {at: 2.0, vx: 0.2}
report: /tmp/omni_gait_scenarios/slope_down.json
