# Stepping in place, two backward pushes of 1.5 N s on the trunk 4.33 s apart (different phases of the
# step), the goal of the honest-physics issue. Impulse in the world frame (the robot faces +x).
duration: 12.0
commands:
  - {at: 0.0, walk_in_place: true}
pushes:
  - {at: 4.0, link: base_link, impulse: [-1.5,0,0]}
  - {at: 8.33, link: base_link, impulse: [-1.5,0,0]}
