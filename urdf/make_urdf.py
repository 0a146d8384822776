#!/usr/bin/env python3
"""Writes the project's robots from parameter sets: urdf/omni_gait.urdf and urdf/kidsize.urdf.

Run with Debian's interpreter:  /usr/bin/python3 urdf/make_urdf.py  (the .urdf files are committed).
Only the standard library is used.

Frames and signs (docs/equations.md, "Frames and signs"): base_link is the trunk, REP 103 (x
forward, y left, z up). Its origin is the HIP CENTRE: the midpoint between the two hip roll/pitch
axis intersections. The gait's zero pose ("straight pose" below) is straight legs parallel to the
trunk, soles parallel to the trunk, arms hanging. The engine's axes in the trunk frame, in that
pose: hip_yaw +z, hip_roll +x, hip_pitch +y, knee +y, ankle_pitch +y, ankle_roll +x,
shoulder_pitch +y, shoulder_roll +x, elbow +y. The hip yaw axis passes through the roll/pitch
intersection; ankle pitch and roll axes intersect; so the Leg Interface's kinematics hold exactly.

A parameter set describes a robot in its straight pose, displacements in trunk axes, plus, per
robot, how its URDF departs from the engine's conventions the way CAD exports do:
  - frames:  each link frame's orientation in the trunk in the straight pose (rpy); the joint
             frame is the child's frame, so each joint's <axis> is expressed in that rotated frame;
  - signs:   -1 where the URDF axis points against the engine's axis (a mirrored axis);
  - zero:    the gait angle (engine sense) each joint has at URDF angle 0 (a knee that is not
             straight at zero); the robot description's joint offset is then
             offset = -sign * zero, the URDF angle at which the gait's zero holds
             (URDF command = sign * gait angle + offset);
  - shifts:  joint origins moved along their own axes (servo horns), e.g. a knee origin beside
             the hip's, so that the straight 3D distance between joint origins is longer than the
             thigh measured between the pitch axes in the hip-pitch plane;
  - names:   the URDF's joint and link names for the engine's canonical ones.
With identity frames, signs +1, zeros 0 and no shifts the output is the project robot's as before.

Masses: each link's mass is given; inertias are those of the solid shapes (box, cylinder, sphere)
of that mass (cylinders of the full segment length), or of a servo-sized box for the links without
collision, about principal axes aligned with the trunk in the straight pose.

OMNI_GAIT (urdf/omni_gait.urdf): a TeenSize humanoid with NimbRo-OP proportions. Dimensions [m]:
thigh 0.22, shank 0.22, hips 0.11 apart, ankle axes 0.039 above the sole, foot 0.208 x 0.132,
sole to head top 0.939. Masses [kg]: trunk 1.8, head 0.3, per leg 1.7, per arm 0.5; 6.5 in all.
Joint names are the engine's, all frames trunk-aligned, all axes along the engine's.

KIDSIZE (urdf/kidsize.urdf): a KidSize humanoid as a CAD export. Dimensions [m]: thigh 0.11 and
shank 0.10 between the pitch axes (hip-pitch plane), the knee origin 0.025 beside the hip pitch and
ankle pitch origins (3D thigh 0.11280, shank 0.10308), hips 0.074 apart, ankle axes 0.03 above the
sole, foot 0.12 x 0.066, sole to head top 0.50. Masses [kg]: trunk 1.0, head 0.15, per leg 0.75,
per arm 0.175; 3.0 in all. Every joint origin is rotated; axes reversed against the engine's:
right hip pitch, right knee, right ankle pitch, right shoulder pitch, right elbow (mirrored) and
left ankle roll. At all-zero URDF angles the knee is hyperextended 16.5 deg and the sole pitched
15 deg toes-up (thigh vertical), so the robot description (urdf/kidsize.yaml) gives the offsets.
Servos: MX-64 at 12 V (6.0 N m, 63 rpm; config/kidsize_servo.yaml).
"""
import math
import os


def box_inertia(m, x, y, z):
    return (m / 12.0 * (y * y + z * z), m / 12.0 * (x * x + z * z), m / 12.0 * (x * x + y * y))


def cyl_inertia(m, r, length):  # axis z
    i = m / 12.0 * (3 * r * r + length * length)
    return (i, i, 0.5 * m * r * r)


def sphere_inertia(m, r):
    i = 0.4 * m * r * r
    return (i, i, i)


# --- rotations (3x3 as tuples of rows) ---------------------------------------------------------
I3 = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


def mat_mul(a, b):
    return tuple(tuple(sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)) for i in range(3))


def mat_vec(a, v):
    return tuple(sum(a[i][k] * v[k] for k in range(3)) for i in range(3))


def transpose(a):
    return tuple(tuple(a[j][i] for j in range(3)) for i in range(3))


def rpy_matrix(r, p, y):
    """URDF's rpy: R = Rz(y) Ry(p) Rx(r)."""
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return ((cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr),
            (sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr),
            (-sp, cp * sr, cp * cr))


def matrix_rpy(m):
    """Inverse of rpy_matrix (roll 0 at the gimbal lock, pitch +-pi/2)."""
    if abs(m[2][0]) < 1.0 - 1e-12:
        return (math.atan2(m[2][1], m[2][2]), math.asin(-m[2][0]), math.atan2(m[1][0], m[0][0]))
    return (0.0, -math.copysign(math.pi / 2, m[2][0]), math.atan2(-m[0][1], m[1][1]))


def axis_angle(a, t):
    """Rotation by t about the unit axis a (Rodrigues)."""
    c, s, x, y, z = math.cos(t), math.sin(t), a[0], a[1], a[2]
    k = 1.0 - c
    return ((c + k * x * x, k * x * y - s * z, k * x * z + s * y),
            (k * x * y + s * z, c + k * y * y, k * y * z - s * x),
            (k * x * z - s * y, k * y * z + s * x, c + k * z * z))


def is_identity(m, tol=1e-12):
    return all(abs(m[i][j] - I3[i][j]) < tol for i in range(3) for j in range(3))


class Urdf:
    def __init__(self, name, fmt="%.6g"):
        self.fmt = fmt
        self.out = ['<?xml version="1.0"?>',
                    '<!-- Generated by urdf/make_urdf.py; edit that script, not this file. -->',
                    '<robot name="%s">' % name,
                    '  <material name="grey"><color rgba="0.6 0.6 0.6 1"/></material>',
                    '  <material name="dark"><color rgba="0.2 0.2 0.2 1"/></material>',
                    '  <material name="orange"><color rgba="1.0 0.5 0.1 1"/></material>']
        self.total_mass = 0.0

    def g(self, x):
        x = 0.0 if abs(x) < 1e-12 else x + 0.0   # no "-0", no rounding noise of exact zeros
        return self.fmt % x

    def f(self, v):
        return " ".join(self.g(x) for x in v)

    def link(self, name, mass=None, com=(0, 0, 0), inertia=None, shape=None, origin=(0, 0, 0),
             material="grey", collide=True, rpy=(0, 0, 0)):
        """rpy: orientation of the inertia's principal axes and of the shape in the link frame."""
        o = ['  <link name="%s">' % name]
        r = self.f(rpy)
        if mass is not None:
            self.total_mass += mass
            ixx, iyy, izz = inertia
            o.append('    <inertial><origin xyz="%s" rpy="%s"/><mass value="%s"/>' % (self.f(com), r, self.g(mass)))
            o.append('      <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/></inertial>'
                     % (self.g(ixx), self.g(iyy), self.g(izz)))
        if shape is not None:
            kind, dims = shape
            if kind == "box":
                geo = '<box size="%s"/>' % self.f(dims)
            elif kind == "cylinder":
                geo = '<cylinder radius="%s" length="%s"/>' % (self.g(dims[0]), self.g(dims[1]))
            else:
                geo = '<sphere radius="%s"/>' % self.g(dims)
            o.append('    <visual><origin xyz="%s" rpy="%s"/><geometry>%s</geometry>'
                     '<material name="%s"/></visual>' % (self.f(origin), r, geo, material))
            if collide:
                o.append('    <collision><origin xyz="%s" rpy="%s"/><geometry>%s</geometry></collision>'
                         % (self.f(origin), r, geo))
        o.append('  </link>')
        self.out += o

    def joint(self, name, parent, child, xyz, axis=None, lower=None, upper=None, servo=None, rpy=(0, 0, 0)):
        kind = "fixed" if axis is None else "revolute"
        o = ['  <joint name="%s" type="%s">' % (name, kind),
             '    <parent link="%s"/><child link="%s"/>' % (parent, child),
             '    <origin xyz="%s" rpy="%s"/>' % (self.f(xyz), self.f(rpy))]
        if axis is not None:
            o.append('    <axis xyz="%s"/>' % self.f(axis))
            o.append('    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>'
                     % (self.g(lower), self.g(upper), self.g(servo["effort"]), self.g(servo["velocity"])))
        o.append('  </joint>')
        self.out += o

    def text(self):
        return "\n".join(self.out + ['</robot>', ''])


# --- parameter sets ------------------------------------------------------------------------------
# Gait-space joint ranges [rad] (engine sense, straight pose = 0); URDF limits = sign * range + offset.
TEEN_RANGES = dict(hip_yaw=(-0.9, 0.9), hip_roll=(-0.7, 0.7), hip_pitch=(-2.0, 1.2), knee=(-0.05, 2.6),
                   ankle_pitch=(-1.3, 1.3), ankle_roll=(-0.7, 0.7), shoulder_pitch=(-3.1, 3.1),
                   shoulder_roll=(-1.6, 1.6), elbow=(-2.5, 0.05))

OMNI_GAIT = dict(
    file="omni_gait.urdf", robot="omni_gait_teensize", fmt="%.6g",
    THIGH=0.22, SHANK=0.22,
    HIP_Y=0.055,           # half the hip joint distance
    YAW_ABOVE_HIP=0.04,    # hip yaw joint above the roll/pitch intersection (same axis)
    ANKLE_H=0.039,         # ankle axes above the sole
    FOOT=(0.208, 0.132, 0.02),
    FOOT_Y_OUT=0.015,      # foot centre outward of the ankle (keeps the feet apart at zero pose)
    TRUNK=(0.12, 0.20, 0.30),
    TRUNK_Z0=0.03,         # trunk box bottom above the hip centre
    HEAD_R=0.065,
    SHOULDER_Y=0.135, SHOULDER_Z=0.30,
    UPPER_ARM=0.17, FOREARM=0.17,
    # origin shifts along the joints' own axes [m] (0: origins at the axis intersections)
    ROLL_X=0.0, PITCH_Y=0.0, KNEE_Y=0.0, ANKLE_PITCH_Y=0.0, ANKLE_ROLL_X=0.0,
    # links: mass [kg] and shape sizes [m]
    mass=dict(trunk=1.8, head=0.3, hip_yaw_link=0.1, hip_roll_link=0.3, thigh=0.5, shank=0.5,
              ankle_link=0.15, foot=0.15, shoulder_link=0.1, upper_arm=0.2, forearm=0.2),
    hip_yaw_box=(0.05, 0.04), hip_roll_box=(0.07, 0.05, 0.05), ankle_box=(0.05, 0.05, 0.04),
    shoulder_box=(0.04, 0.04, 0.04),
    thigh_cyl=(0.035, 0.06), shank_cyl=(0.03, 0.06),      # radius, length shortened by
    upper_arm_cyl=(0.025, 0.04), forearm_cyl=(0.022, 0.02),
    ranges=TEEN_RANGES,
    LEG_SERVO=dict(effort=10.0, velocity=5.8),   # EX-106 / MX-106 class [N m], [rad/s]
    ARM_SERVO=dict(effort=6.0, velocity=6.6),    # MX-64 class
    frames={}, signs={}, zero={}, joint_names={}, link_names={},
    expect_mass=6.5, expect_height=0.939, rotated_origins=False,
)

H = math.pi / 2
KIDSIZE = dict(
    file="kidsize.urdf", robot="omni_gait_kidsize", fmt="%.9g",
    THIGH=0.11, SHANK=0.10,   # between the pitch axes, in the hip-pitch plane
    HIP_Y=0.037, YAW_ABOVE_HIP=0.03, ANKLE_H=0.03,
    FOOT=(0.12, 0.066, 0.012), FOOT_Y_OUT=0.01,
    TRUNK=(0.09, 0.13, 0.15), TRUNK_Z0=0.02, HEAD_R=0.045,
    SHOULDER_Y=0.09, SHOULDER_Z=0.145, UPPER_ARM=0.08, FOREARM=0.09,
    ROLL_X=-0.01,          # hip roll origin 1 cm behind the hip centre (on the roll axis)
    PITCH_Y=0.005,         # hip pitch origin 5 mm outward (on the pitch axis)
    KNEE_Y=0.03,           # knee origin 3 cm outward of the hip centre: 2.5 cm beside the hip pitch origin
    ANKLE_PITCH_Y=0.005,   # ankle pitch origin 5 mm outward (on its axis), 2.5 cm inside the knee's
    ANKLE_ROLL_X=0.01,     # ankle roll origin 1 cm in front of the ankle point (on the roll axis)
    mass=dict(trunk=1.0, head=0.15, hip_yaw_link=0.05, hip_roll_link=0.15, thigh=0.17, shank=0.16,
              ankle_link=0.14, foot=0.08, shoulder_link=0.05, upper_arm=0.07, forearm=0.055),
    hip_yaw_box=(0.035, 0.03), hip_roll_box=(0.05, 0.035, 0.035), ankle_box=(0.04, 0.035, 0.03),
    shoulder_box=(0.03, 0.03, 0.03),
    thigh_cyl=(0.02, 0.04), shank_cyl=(0.018, 0.04), upper_arm_cyl=(0.015, 0.03), forearm_cyl=(0.013, 0.015),
    # the knee's stop lets it reach the CAD zero (16.5 deg hyperextended): every URDF range holds 0
    ranges=dict(TEEN_RANGES, knee=(-0.31, 2.4)),
    LEG_SERVO=dict(effort=6.0, velocity=6.6),    # MX-64 at 12 V: 6.0 N m, 63 rpm
    ARM_SERVO=dict(effort=6.0, velocity=6.6),
    # link frames in the trunk, straight pose (rpy) [rad]: z along the joint axis mostly, as CAD
    # exporters write them, some mirrored, some at odd angles (the axis then has odd components)
    frames=dict(head=(0, 0, H),
                left_hip_yaw_link=(0, 0, H), left_hip_roll_link=(0, H, 0), left_thigh=(-H, 0, 0),
                left_shank=(H, 0, math.pi), left_ankle_link=(0, 0, 0.2), left_foot=(math.pi, 0, 0),
                left_shoulder_link=(-H, 0, 0), left_upper_arm=(0, H, 0), left_forearm=(0.4, 0, 0),
                right_hip_yaw_link=(0, 0, -H), right_hip_roll_link=(0, -H, math.pi), right_thigh=(H, 0, 0),
                right_shank=(H, 0.3, 0), right_ankle_link=(0, 0, -0.2), right_foot=(0, 0, math.pi),
                right_shoulder_link=(H, 0, 0), right_upper_arm=(0, H, H), right_forearm=(0, 0, H)),
    signs=dict(right_hip_pitch=-1, right_knee=-1, right_ankle_pitch=-1, right_shoulder_pitch=-1,
               right_elbow=-1, left_ankle_roll=-1),
    # gait angle at URDF zero: knee hyperextended 16.5 deg, sole (hip + knee + ankle pitch) 15 deg toes-up
    zero=dict(left_knee=math.radians(-16.5), right_knee=math.radians(-16.5),
              left_ankle_pitch=math.radians(-15.0 + 16.5), right_ankle_pitch=math.radians(-15.0 + 16.5)),
    joint_names=dict(
        left_hip_yaw="LHipYaw", left_hip_roll="LHipRoll", left_hip_pitch="LHipPitch", left_knee="LKnee",
        left_ankle_pitch="LAnklePitch", left_ankle_roll="LAnkleRoll", left_sole_joint="LSoleFixed",
        left_shoulder_pitch="LShoulderPitch", left_shoulder_roll="LShoulderRoll", left_elbow="LElbow",
        right_hip_yaw="r_hip_yaw_joint", right_hip_roll="r_hip_roll_joint", right_hip_pitch="r_hip_pitch_joint",
        right_knee="r_knee_joint", right_ankle_pitch="r_ankle_pitch_joint", right_ankle_roll="r_ankle_roll_joint",
        right_sole_joint="r_sole_fixed", right_shoulder_pitch="r_shoulder_pitch_joint",
        right_shoulder_roll="r_shoulder_roll_joint", right_elbow="r_elbow_joint", neck="HeadFixed"),
    link_names=dict(
        head="Head", left_hip_yaw_link="LPelvisYaw", left_hip_roll_link="LHipBlock", left_thigh="LThigh",
        left_shank="LShank", left_ankle_link="LAnkleBlock", left_foot="LFoot", left_sole="LSole",
        left_shoulder_link="LShoulderBlock", left_upper_arm="LUpperArm", left_forearm="LForearm",
        right_hip_yaw_link="r_pelvis_yaw_link", right_hip_roll_link="r_hip_block_link", right_thigh="r_thigh_link",
        right_shank="r_shank_link", right_ankle_link="r_ankle_block_link", right_foot="r_foot_link",
        right_sole="r_sole_link", right_shoulder_link="r_shoulder_block_link", right_upper_arm="r_upper_arm_link",
        right_forearm="r_forearm_link"),
    expect_mass=3.0, expect_height=0.50, rotated_origins=True,
)


def offsets(P):
    """The robot description's joint offsets: URDF angle at the gait's zero, -sign * zero."""
    return {j: -P["signs"].get(j, 1) * z for j, z in P["zero"].items()}


def build(P):
    """The URDF text of parameter set P, its total mass and its height (sole to head top)."""
    u = Urdf(P["robot"], P["fmt"])
    frames, signs, zero = P["frames"], P["signs"], P["zero"]
    jname = lambda j: P["joint_names"].get(j, j)
    lname = lambda l: P["link_names"].get(l, l)
    frame = lambda l: rpy_matrix(*frames[l]) if l in frames else I3
    m = P["mass"]

    def link(name, mass, com, inertia, shape, origin, material="grey", collide=True):
        # geometry given in trunk axes (straight pose), trunk-aligned shapes: into the link frame
        rt = transpose(frame(name))
        u.link(lname(name), mass, mat_vec(rt, com), inertia, shape, mat_vec(rt, origin), material, collide,
               matrix_rpy(rt))

    def joint(name, parent, child, d, axis=None, role=None, servo=None):
        # d: child origin - parent origin in trunk axes (straight pose); axis: the engine's, in the trunk
        rp, rc = frame(parent), frame(child)
        xyz = mat_vec(transpose(rp), d)
        rel = mat_mul(transpose(rp), rc)
        if axis is None:
            rpy = matrix_rpy(rel)
            u.joint(jname(name), lname(parent), lname(child), xyz, rpy=rpy)
        else:
            s, z = signs.get(name, 1), zero.get(name, 0.0)
            off = -s * z
            a = mat_vec(transpose(rc), tuple(s * c for c in axis))
            # at URDF angle `off` the child has its straight-pose frame: origin = rel * Rot(a, -off)
            rot = mat_mul(rel, axis_angle(a, -off)) if off != 0.0 else rel
            rpy = matrix_rpy(rot)
            back = rpy_matrix(*rpy)
            assert all(abs(back[i][k] - rot[i][k]) < 1e-12 for i in range(3) for k in range(3)), name
            lo, hi = P["ranges"][role]
            lower, upper = sorted((s * lo + off, s * hi + off))
            u.joint(jname(name), lname(parent), lname(child), xyz, a, lower, upper, servo, rpy=rpy)
        if P["rotated_origins"]:
            assert not is_identity(rpy_matrix(*rpy), 1e-6), "joint %s has no rotated origin" % name

    THIGH, SHANK, ANKLE_H, FOOT, FOOT_Y_OUT = P["THIGH"], P["SHANK"], P["ANKLE_H"], P["FOOT"], P["FOOT_Y_OUT"]
    TRUNK, TRUNK_Z0, HEAD_R, HIP_Y, YAW = P["TRUNK"], P["TRUNK_Z0"], P["HEAD_R"], P["HIP_Y"], P["YAW_ABOVE_HIP"]
    RX, PY, KY, APY, ARX = P["ROLL_X"], P["PITCH_Y"], P["KNEE_Y"], P["ANKLE_PITCH_Y"], P["ANKLE_ROLL_X"]
    UA, FA = P["UPPER_ARM"], P["FOREARM"]
    LEG, ARM = P["LEG_SERVO"], P["ARM_SERVO"]

    # Trunk: a solid box (computer, battery, servos' electronics).
    tz = TRUNK_Z0 + TRUNK[2] / 2
    link("base_link", m["trunk"], (0, 0, tz), box_inertia(m["trunk"], *TRUNK), ("box", TRUNK), (0, 0, tz), "orange")
    # Head on a fixed neck (no head joints: the gait does not use them).
    joint("neck", "base_link", "head", (0, 0, TRUNK_Z0 + TRUNK[2]))
    link("head", m["head"], (0, 0, HEAD_R), sphere_inertia(m["head"], HEAD_R), ("sphere", HEAD_R), (0, 0, HEAD_R),
         "dark")

    X, Y, Z = (1, 0, 0), (0, 1, 0), (0, 0, 1)
    for side, s in (("left", 1.0), ("right", -1.0)):
        p = side + "_"
        # hip yaw: the yaw servo's bracket, between the trunk and the hip roll/pitch block
        joint(p + "hip_yaw", "base_link", p + "hip_yaw_link", (0, s * HIP_Y, YAW), Z, "hip_yaw", LEG)
        bx, by = P["hip_yaw_box"]
        link(p + "hip_yaw_link", m["hip_yaw_link"], (0, 0, -YAW / 2), box_inertia(m["hip_yaw_link"], bx, by, YAW),
             ("box", (bx, by, YAW)), (0, 0, -YAW / 2), collide=False)
        # hip roll and hip pitch intersect: the two-servo hip block
        joint(p + "hip_roll", p + "hip_yaw_link", p + "hip_roll_link", (RX, 0, -YAW), X, "hip_roll", LEG)
        hb = P["hip_roll_box"]
        link(p + "hip_roll_link", m["hip_roll_link"], (0 - RX, 0, 0), box_inertia(m["hip_roll_link"], *hb),
             ("box", hb), (0 - RX, 0, 0), "dark", collide=False)
        joint(p + "hip_pitch", p + "hip_roll_link", p + "thigh", (0 - RX, s * PY, 0), Y, "hip_pitch", LEG)
        r, short = P["thigh_cyl"]
        c = (0, s * (KY - PY) / 2, -THIGH / 2)
        link(p + "thigh", m["thigh"], c, cyl_inertia(m["thigh"], r, THIGH), ("cylinder", (r, THIGH - short)), c)
        joint(p + "knee", p + "thigh", p + "shank", (0, s * (KY - PY), -THIGH), Y, "knee", LEG)
        r, short = P["shank_cyl"]
        c = (0, s * (APY - KY) / 2, -SHANK / 2)
        link(p + "shank", m["shank"], c, cyl_inertia(m["shank"], r, SHANK), ("cylinder", (r, SHANK - short)), c)
        # ankle pitch and ankle roll intersect: the two-servo ankle block, then the foot
        joint(p + "ankle_pitch", p + "shank", p + "ankle_link", (0, s * (APY - KY), -SHANK), Y, "ankle_pitch", LEG)
        ab = P["ankle_box"]
        c = (0, 0 - s * APY, 0)
        link(p + "ankle_link", m["ankle_link"], c, box_inertia(m["ankle_link"], *ab), ("box", ab), c, "dark",
             collide=False)
        joint(p + "ankle_roll", p + "ankle_link", p + "foot", (ARX, 0 - s * APY, 0), X, "ankle_roll", LEG)
        fz = -ANKLE_H + FOOT[2] / 2
        c = (0 - ARX, s * FOOT_Y_OUT, fz)
        link(p + "foot", m["foot"], c, box_inertia(m["foot"], *FOOT), ("box", FOOT), c, "orange")
        # the sole centre, a massless frame for tools (lumped into the foot by the simulator)
        joint(p + "sole_joint", p + "foot", p + "sole", (0 - ARX, s * FOOT_Y_OUT, -ANKLE_H))
        link(p + "sole", None, (0, 0, 0), None, None, (0, 0, 0))

        # arms: shoulder pitch, shoulder roll (intersecting), elbow
        joint(p + "shoulder_pitch", "base_link", p + "shoulder_link", (0, s * P["SHOULDER_Y"], P["SHOULDER_Z"]), Y,
              "shoulder_pitch", ARM)
        sb = P["shoulder_box"]
        link(p + "shoulder_link", m["shoulder_link"], (0, 0, 0), box_inertia(m["shoulder_link"], *sb),
             ("box", sb), (0, 0, 0), "dark", collide=False)
        joint(p + "shoulder_roll", p + "shoulder_link", p + "upper_arm", (0, 0, 0), X, "shoulder_roll", ARM)
        r, short = P["upper_arm_cyl"]
        link(p + "upper_arm", m["upper_arm"], (0, 0, -UA / 2), cyl_inertia(m["upper_arm"], r, UA),
             ("cylinder", (r, UA - short)), (0, 0, -UA / 2))
        joint(p + "elbow", p + "upper_arm", p + "forearm", (0, 0, -UA), Y, "elbow", ARM)
        r, short = P["forearm_cyl"]
        link(p + "forearm", m["forearm"], (0, 0, -FA / 2), cyl_inertia(m["forearm"], r, FA),
             ("cylinder", (r, FA - short)), (0, 0, -FA / 2))

    height = THIGH + SHANK + ANKLE_H + TRUNK_Z0 + TRUNK[2] + 2 * HEAD_R
    assert abs(u.total_mass - P["expect_mass"]) < 1e-9, u.total_mass
    assert abs(height - P["expect_height"]) < 1e-9, height
    return u.text(), u.total_mass, height


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    for P in (OMNI_GAIT, KIDSIZE):
        text, mass, height = build(P)
        path = os.path.join(here, P["file"])
        with open(path, "w") as fh:
            fh.write(text)
        print("wrote %s: %.3f kg, %.3f m tall" % (path, mass, height))
        for j, o in sorted(offsets(P).items()):
            print("  joint offset %s (%s): %.10f rad" % (j, P["joint_names"].get(j, j), o))


if __name__ == "__main__":
    main()
