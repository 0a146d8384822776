# Walking forward at 0.2 m/s over a 2 cm board (0.3 m long, 1 m wide, from x = 0.5 m), after 2 s
# stepping in place. Measured: the swing foot's toe stubs the board's edge and the robot falls
# backward (at 5.56 s; 0.1, 0.15, 0.25 m/s fall too, see README.md here).
duration: 14.0
world:
  obstacles:
    - {name: board, size: [0.3, 1.0, 0.02], position: [0.65, 0.0, 0.01]}
commands:
  - {at: 0.0, walk_in_place: true}
  - {at: 2.0, vx: 0.2}
report: /tmp/omni_gait_scenarios/board.json
