# Turning clockwise at full gait velocity (wz beyond max_velocity/phi is bounded to V~phi = -1 by the
# p-norm bound (20)) for 20 s after 12 s stepping in place (the feedback's reference learned first):
# lab/studies/feedback_board/feedback_board.yaml's first set (board search c, #40) fell here in 11 s.
duration: 32.0
commands:
  - {at: 0.0, walk_in_place: true}
  - {at: 12.0, wz: -1.0}
