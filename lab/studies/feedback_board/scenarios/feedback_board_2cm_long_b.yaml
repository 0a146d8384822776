# 45 s (long enough to get past the board's end at 2.3 m): walking forward at 0.12 m/s onto, across and off a 2 cm board (0.3 m long, 1 m wide) from x = 2.05 m, after
# 2 s stepping in place: the board 2.0 cm high is reached after about 15 s of walking, when the balance
# feedback has learned its reference at this speed (learn_strides 20: about 12 s) and acts; at
# x = 0.5 m (scenarios/board_2cm.yaml) it would meet the board with its corrections still faded out.
duration: 45.0
world:
  obstacles:
    - {name: board, size: [0.3, 1.0, 0.02], position: [2.2, 0.0, 0.01]}
commands:
  - {at: 0.0, walk_in_place: true}
  - {at: 2.0, vx: 0.12}
