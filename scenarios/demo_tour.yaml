# The demo tour (launch/demo.launch): forward, sideways, turning, a curve, stop.
duration: 30.0
commands:
  - {at: 0.0, vx: 0.2}                 # forward
  - {at: 6.0, vy: 0.08}                # sideways to the left
  - {at: 11.0, vy: -0.08}              # sideways to the right
  - {at: 16.0, wz: 0.5}                # turning on the spot
  - {at: 21.0, vx: 0.2, wz: 0.3}       # a curve
  - {at: 27.0, vx: 0.0}                # stop
report: /tmp/omni_gait_demo_tour.json
