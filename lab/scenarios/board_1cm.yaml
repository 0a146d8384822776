# Walking forward at 0.12 m/s onto, across and off a 1 cm board (0.3 m long, 1 m wide, from x = 0.5 m
# to 0.8 m) after 2 s stepping in place: the paper's "stepping on small objects on the floor"; the
# honest-physics issue asks for >= 0.1 m/s without a fall, open loop.
duration: 16.0
world:
  obstacles:
    - {name: board, size: [0.3, 1.0, 0.01], position: [0.65, 0.0, 0.005]}
commands:
  - {at: 0.0, walk_in_place: true}
  - {at: 2.0, vx: 0.12}
