# ODE settings of sim_node (src/sim/sim_config.h). Every key can be overridden by a private ROS
# parameter of the same name (e.g. _physics_dt:=0.0005). Units in brackets.
physics_dt: 0.001          # physics step [s]
gravity: 9.81              # [m/s^2], downward
# Solver: "quick" = dWorldQuickStep (projected Gauss-Seidel, cost linear in the iterations);
# "step" = dWorldStep (exact Dantzig LCP, about 6x slower). 20 iterations keep the robot standing
# and walking at a real-time factor above 20 on one core; more iterations make joints and contacts
# stiffer and more exact (the friction anchors below remove the foot creep that PGS leaves).
solver: quick
iterations: 20             # QuickStep iterations [1]
sor: 1.3                   # QuickStep over-relaxation [1]
erp: 0.2                   # joint error reduction per step [1] (ODE default)
cfm: 1.0e-7                # joint constraint force mixing [m/N]: nearly rigid hinges
stop_erp: 0.2              # joint limit error reduction [1]
stop_cfm: 1.0e-6           # joint limit softness [rad/(N m)]
# Contacts: friction pyramid (dContactApprox1) with mu = 1 (rubber-like soles on carpet), no bounce.
# Soft contact: with dt = 1 ms, erp 0.2 and cfm 1e-4 give per contact point a spring of
# kp = erp / (dt cfm) = 2e6 N/m and a damper of kd = (1 - erp) / cfm = 8e3 N s/m: a stiff,
# strongly damped floor that lets neither the robot sink (< 0.1 mm) nor chatter.
mu: 1.0                    # Coulomb friction coefficient [1]
contact_erp: 0.2           # [1]
contact_cfm: 1.0e-4        # [m/N]
bounce: 0.0                # restitution [1]
max_contacts: 4            # contact points per geom pair: a box on the floor needs 4 (its corners)
# Static friction anchors (src/sim/contacts.h): each step removes this fraction of a sticking
# contact's slip, within the friction cone; without them (0) the iterative solver lets a standing
# foot creep about 0.5 mm/s at 20 iterations.
anchor_erp: 0.2            # [1]
surface_layer: 0.0005      # penetration allowed before ERP pushes back [m]; avoids contact jitter
max_correcting_vel: 1.0    # largest depenetration speed [m/s]
seed: 0                    # ODE random seed (dRandSetSeed at every build and reset) [1]
# Start: base_link above (start_x, start_y), heading start_yaw, lowered until its lowest point is
# start_clearance above the floor; joints at start_positions (others 0).
start_x: 0.0               # [m]
start_y: 0.0               # [m]
start_yaw: 0.0             # [rad]
start_clearance: 0.0005    # [m]
# ~fallen: trunk tilted more than fall_tilt, or base_link below fall_height_ratio x standing height.
fall_tilt: 1.0471975511965976   # 60 deg [rad]
fall_height_ratio: 0.5     # [1]
# imu: orientation and angular velocity exact; the specific force (from the trunk's velocity change
# per step) passes a first-order low-pass of this time constant, like an accelerometer's DLPF.
imu_filter: 0.005          # [s]
# The halt pose of config/dynaped.yaml (Table I: eta 0.02, leg roll 0.1 outward, leg pitch 0.02,
# foot roll 0.03 outward), through the Leg Interface; test_sim checks it against the library.
# Arms hang straight (the gait's default ArmConfig).
start_positions:
  left_hip_roll: 0.1
  left_hip_pitch: -0.1803348423231197
  left_knee: 0.40066968464623937
  left_ankle_pitch: -0.22033484232311967
  left_ankle_roll: -0.07
  right_hip_roll: -0.1
  right_hip_pitch: -0.1803348423231197
  right_knee: 0.40066968464623937
  right_ankle_pitch: -0.22033484232311967
  right_ankle_roll: 0.07
# Static boxes: size [x, y, z] [m], pose [x, y, z, roll, pitch, yaw] of the centre [m, rad].
# Example, the 2 cm board of the paper's experiment:
#   - {name: board, size: [0.3, 1.0, 0.02], pose: [0.4, 0.0, 0.01, 0, 0, 0]}
obstacles: []
