// URDF -> rigid bodies for ODE. PhysicsModel is the kinematic and inertial description read from a
// URDF with urdfdom (links joined by fixed joints are lumped into one body, as Gazebo does);
// buildOdeRobot() creates the ODE bodies (at the bodies' centres of mass, with their inertia
// tensors), collision geoms and hinges (with limits and Coulomb friction) in a given pose.
#pragma once

#include <ode/ode.h>

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace omni_gait {
namespace sim {

/// A collision shape of a body, in the frame of the body's root link.
struct Shape {
  enum Type { kBox, kSphere, kCylinder } type = kBox;
  Eigen::Vector3d dims = Eigen::Vector3d::Zero();  ///< box edges / (radius) / (radius, length) [m]
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< in the root link's frame
};

/// One URDF link.
struct Link {
  std::string name;
  int parent = -1;   ///< parent link index (-1 for the root)
  int joint = -1;    ///< index of the movable joint whose child this is, or -1 (root or fixed)
  int body = 0;      ///< the body this link belongs to
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< parent frame -> this frame at q = 0
  Eigen::Isometry3d in_body = Eigen::Isometry3d::Identity();  ///< this frame in the body root link's frame
  double mass = 0.0;                 ///< this link's own mass [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< own centre of mass, link frame [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< own inertia about com, link frame [kg m^2]
};

/// One movable (revolute) joint.
struct Joint {
  std::string name;
  int child_link = -1;
  int parent_body = -1, child_body = -1;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit axis in the child link frame
  double lower = -1e9, upper = 1e9;  ///< position limits [rad] (continuous: none)
  double effort = 0.0, velocity = 0.0;  ///< URDF limits [N m], [rad/s] (informative)
};

/// One rigid body: a movable link with the fixed-joint links lumped into it.
struct Body {
  std::string name;  ///< its root link's name
  int root_link = -1;
  double mass = 0.0;                               ///< [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();   ///< in the root link frame [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about com, root link axes [kg m^2]
  std::vector<Shape> shapes;
};

/// The robot's rigid-body physics as read from a URDF: links, hinges with their dynamics, lumped
/// bodies with masses, inertias and collision shapes. Links are stored parents first. What the gait
/// reads from the same URDF (leg and arm chains, joint map, signs, offsets, limits, lengths, the
/// halt pose) is the robot layer's (robot/robot_model.h, omni_gait::robot::RobotModel); the
/// simulator takes its joint roles and start pose from there.
struct PhysicsModel {
  std::vector<Link> links;
  std::vector<Joint> joints;
  std::vector<Body> bodies;  ///< bodies[0] holds the root link
  /// What the reading changed, one line each, for the programs to say once: "link X: mesh Y
  /// collides as its bounding box A x B x C m" per mesh of a link that collides only as meshes.
  std::vector<std::string> notes;

  /// Parses `xml`; false with a one-line `*error` when the URDF is invalid or unsupported
  /// (prismatic/floating/planar joints, a movable link without mass, a link that collides only as
  /// meshes of which one cannot be read). Mesh collisions beside a link's boxes, spheres and
  /// cylinders are ignored; a link that collides only as meshes collides as their bounding boxes
  /// (mesh_bounds.h: read with assimp; relative file names from `urdf_dir`, the URDF file's
  /// folder, "" when not known), each posed by its collision's origin, with a line in `notes`.
  static bool fromUrdf(const std::string& xml, PhysicsModel* out, std::string* error,
                       const std::string& urdf_dir = "");

  int linkIndex(const std::string& name) const;
  int jointIndex(const std::string& name) const;
  double totalMass() const;

  /// World poses of all links for joint angles q (size joints.size()) [rad] and root pose.
  void forwardKinematics(const std::vector<double>& q, const Eigen::Isometry3d& root,
                         std::vector<Eigen::Isometry3d>* link_poses) const;
};

/// ODE objects of a built robot.
/// A servo's rotor: a body hinged to the joint's parent body, geared to the child.
struct OdeRotor {
  dBodyID body = nullptr;
  dJointID hinge = nullptr;  ///< rotor -> parent, axis such that its rate is +ratio x the joint's
  dJointID gear = nullptr;   ///< transmission rotor -> child (parallel axes)
  double ratio = 1.0;        ///< rotor speed / joint speed [1]
  int parent_body = -1;
  Eigen::Isometry3d in_parent = Eigen::Isometry3d::Identity();  ///< rotor pose in the parent body's frame
};

struct OdeRobot {
  std::vector<dBodyID> bodies;
  std::vector<dJointID> joints;
  std::vector<dGeomID> geoms;
  std::vector<OdeRotor> rotors;  ///< per joint; body == nullptr: the joint has no rotor
};

/// Geom categories (dGeomSetCategoryBits): the left and the right leg (the bodies below each hip
/// yaw joint, legOfBodies()) collide with each other, every robot geom collides with the world,
/// nothing else within the robot.
enum GeomCategory : unsigned long {
  kCatWorld = 1ul,
  kCatBody = 2ul,
  kCatLeftLeg = 4ul,
  kCatRightLeg = 8ul,
};

/// The gearbox of one joint's servo (servo.h, step 3).
struct JointDrive {
  double armature = 0.0;  ///< reflected rotor inertia about the joint axis [kg m^2]
  double coulomb = 0.0;   ///< Coulomb friction of the gear train at the output [N m] (updated per step)
  double backlash = 0.0;  ///< total play of the gear train at the output [rad]
};

/// How the gearboxes are built in ODE.
struct DriveModel {
  /// true: each servo with armature or backlash gets a rotor body on the parent, geared to the
  /// child by an ODE transmission joint (parallel axes, `ratio`, backlash): the armature acts on
  /// the joint's relative motion and the gear has play. false: the armature is added to the child
  /// body's inertia about the joint axis (its absolute motion; no backlash).
  bool rotor = true;
  double ratio = 20.0;        ///< virtual gear ratio rotor : joint [1] (the real 225 is too stiff numerically)
  double rotor_mass = 0.002;  ///< rotor body mass [kg], taken from the parent body (total mass kept)
  double gear_erp = 0.2;      ///< error reduction of the gear mesh [1]
  double gear_cfm = 1e-7;     ///< softness of the gear mesh [m/N]
};

/// Per body of `m`: 0 when it lies below the joint `leg_root[0]` (the right leg), 1 below
/// `leg_root[1]` (the left leg), else -1 (a name that is "" or not in `m` heads no leg).
std::vector<int> legOfBodies(const PhysicsModel& m, const std::array<std::string, 2>& leg_root);

/// Creates the robot in `world`/`space` in its zero pose with the root link at the origin (ODE
/// takes a hinge's zero angle from the pose at creation). `drives[j]` is joint j's gearbox:
/// its Coulomb friction becomes the hinge's friction (dParamVel = 0, dParamFMax); its armature and
/// backlash are built as `model` says. Hinges are attached (child, parent), so that
/// dJointGetHingeAngle is the URDF angle (child about +axis w.r.t. the parent). `body_leg`
/// (legOfBodies(); empty: no legs) puts the two legs' geoms in kCatRightLeg and kCatLeftLeg.
OdeRobot buildOdeRobot(const PhysicsModel& m, dWorldID world, dSpaceID space,
                       const std::vector<JointDrive>& drives, const DriveModel& model,
                       const std::vector<int>& body_leg, double stop_erp, double stop_cfm);

/// Moves the bodies to the link poses of forwardKinematics() and zeroes their velocities.
void placeOdeRobot(const PhysicsModel& m, const OdeRobot& r,
                   const std::vector<Eigen::Isometry3d>& link_poses);

/// Eigen <-> ODE rotation helpers.
void toOde(const Eigen::Matrix3d& R, dMatrix3 out);
Eigen::Matrix3d fromOde(const dReal* R);

}  // namespace sim
}  // namespace omni_gait
