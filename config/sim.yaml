# ODE settings of sim_node (src/sim/sim_config.h). Every key can be overridden by a private ROS
# parameter of the same name (e.g. _physics_dt:=0.001). Units in brackets.
# Solver: "step" = dWorldStep (exact Dantzig LCP) or "quick" = dWorldQuickStep (projected
# Gauss-Seidel, cost linear in the iterations). The default is the exact solver at 2 ms steps with
# the gears' Coulomb friction outside the LCP (friction_speed below): forward, sideways and
# turning speeds within 1.3 % of the exact solver at 1 ms with ODE friction rows, real-time factor
# about 15-20 on one core. QuickStep does not converge on this robot: at 20 iterations it walks
# 15 % faster than the exact solver and falls where it does not; it needs about 100 iterations to
# come within 1 % (real-time factor 5). The trade-off is measured in docs/results.md ("Solver settings").
physics_dt: 0.002          # physics step [s]
gravity: 9.81              # [m/s^2], downward
# A tilted floor (tune_gait's robustness draws): turned right-handed about world x, then y; the
# gravity is turned instead of the floor (the same physics for a plane). floor_tilt_x > 0 raises
# the floor on the left (+y); floor_tilt_y > 0 lowers it ahead (+x): downhill.
floor_tilt_x: 0.0          # [rad] about world x
floor_tilt_y: 0.0          # [rad] about world y
solver: step
iterations: 20             # QuickStep iterations [1] (solver: quick only)
sor: 1.3                   # QuickStep over-relaxation [1] (solver: quick only)
erp: 0.2                   # joint error reduction per step [1] (ODE default)
cfm: 1.0e-7                # joint constraint force mixing [m/N]: nearly rigid hinges
stop_erp: 0.2              # joint limit error reduction [1]
stop_cfm: 1.0e-6           # joint limit softness [rad/(N m)]
# Contacts: friction pyramid (dContactApprox1) with mu = 1 (rubber-like soles on carpet), no bounce;
# its first axis follows the slip, so friction is isotropic (src/sim/contacts.h).
# Soft contact: per contact point a spring kp = erp / (dt cfm) and a damper kd = (1 - erp) / cfm;
# at dt = 2 ms, erp 0.333 and cfm 8.33e-5 give kp = 2e6 N/m and kd = 8e3 N s/m (the same as erp
# 0.2, cfm 1e-4 at 1 ms): a stiff, strongly damped floor that lets neither the robot sink
# (< 0.1 mm) nor chatter. (For another dt: cfm = 1 / (dt kp + kd), erp = dt kp cfm.)
mu: 1.0                    # Coulomb friction coefficient [1]
contact_erp: 0.333         # [1]
contact_cfm: 8.33e-5       # [m/N]
bounce: 0.0                # restitution [1]
max_contacts: 4            # contact points per geom pair: a box on the floor needs 4 (its corners)
# Static friction anchors (src/sim/contacts.h), for solver: quick: its iterative solve leaves a
# small tangential velocity at sticking contacts, so that a standing foot creeps about 0.9 mm/s;
# an anchor asks the friction rows to remove this fraction of the contact's slip per step, within
# the friction cone (creep 0.003 mm/s). The exact solver does not need them (creep 0.008 mm/s).
anchor_erp: 0              # [1]
# A sliding contact drags its anchor along: the anchor keeps at most this much elastic slip (a
# rubber sole's give), so after a slide it pulls back at most this far and never undoes the slide.
anchor_max_slip: 0.0001    # [m]
# Servo gearboxes (src/sim/urdf_world.h). rotor_ratio 0 (default): the armature is added to the
# child body about the joint axis (it then also resists the child's absolute rotation, the usual
# approximation) and the backlash is modelled in the servo (servo.h). rotor_ratio > 0: each servo
# with armature gets a rotor body on the joint's parent, geared to the child by an ODE transmission
# joint with the servo's backlash, so that the armature acts on the joint's relative motion only;
# the virtual gear ratio is lower than the real 225 (the rotor's own inertia armature / ratio^2
# also turns with the parent). It needs solver: step and costs about 6x the time; the difference
# in walking is measured in docs/results.md ("Solver settings").
rotor_ratio: 0             # [1]
rotor_mass: 0.002          # [kg] per rotor, taken from the parent link (total mass kept)
gear_erp: 0.2              # [1]
gear_cfm: 1.0e-7           # [m/N]
surface_layer: 0.0005      # penetration allowed before ERP pushes back [m]; avoids contact jitter
max_correcting_vel: 1.0    # largest depenetration speed [m/s]
seed: 0                    # ODE random seed (dRandSetSeed at every build and reset) [1]
# Start: the root link above (start_x, start_y), heading start_yaw, lowered until its lowest point is
# start_clearance above the floor; joints in the start pose (start_positions below).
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
# Gear Coulomb friction (servo.h: c + k |tau_m|): friction_speed 0 = ODE friction rows (exact
# stiction, but bounded rows make the exact solver about 2.4x slower); > 0 = an explicit
# friction -c sat(w / friction_speed), i.e. linear below this joint speed.
friction_speed: 0.1        # [rad/s]
# ~push refuses larger impulses (a 6.5 kg robot hit by 20 N s would fly off at 3 m/s).
max_push_impulse: 20.0     # [N s]
# Start pose: sim_node and walk_probe start the robot in the gait's halt pose on that robot, through
# the robot layer (src/sim/sim_robot.h: the engine's first output, with the robot description's
# names, signs and offsets): sim_node's ~gait_config (default Table I, config/dynaped.yaml) and
# ~robot_config (robot.yaml; default the canonical joint names), walk_probe's --config and --robot.
# For the project robot and Table I that is eta 0.02, leg roll 0.1 outward, leg pitch 0.02, foot
# roll 0.03 outward through the Leg Interface, arms hanging (the list this file held before, to the
# last bit). start_positions (URDF joint: rad) are put on top of it; e.g. {left_knee: 0.5}.
start_positions: {}
# Static boxes: size [x, y, z] [m], pose [x, y, z, roll, pitch, yaw] of the centre [m, rad].
# Example, the 2 cm board of the paper's experiment:
#   - {name: board, size: [0.3, 1.0, 0.02], pose: [0.4, 0.0, 0.01, 0, 0, 0]}
obstacles: []
