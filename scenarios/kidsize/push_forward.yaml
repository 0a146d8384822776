# The KidSize robot (urdf/kidsize.urdf, 3.0 kg) walking in place; at 4 s a push of 0.7 N s on the
# trunk, the project robot's 1.5 N s goal scaled by mass (1.5 x 3.0 / 6.5 = 0.69 N s: the same
# change of the centre of mass velocity, 0.23 m/s). Run with the robot's files:
#   rosrun omni_gait run_scenario scenarios/kidsize/push_forward.yaml --config config/kidsize.yaml \
#     --urdf urdf/kidsize.urdf --robot urdf/kidsize.yaml --servo-config config/kidsize_servo.yaml
duration: 8.0
commands:
  - {at: 0.0, walk_in_place: true}
pushes:
  - {at: 4.0, link: base_link, impulse: [0.7, 0, 0]}
