# Walking in place; at 4 s a backward push of 1.5 N s on the trunk (goal: 1.5 N s in each direction).
# Impulse in the world frame (the robot faces +x): [-1.5, 0, 0].
duration: 8.0
commands:
  - {at: 0.0, walk_in_place: true}
pushes:
  - {at: 4.0, link: base_link, impulse: [-1.5, 0, 0]}
report: /tmp/omni_gait_scenarios/push_backward.json
