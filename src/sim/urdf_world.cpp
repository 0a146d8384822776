#include "urdf_world.h"

#include "mesh_bounds.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cstdint>

#include <cmath>
#include <map>

namespace omni_gait {
namespace sim {
namespace {

Eigen::Isometry3d toIso(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized().toRotationMatrix();
  return T;
}


}  // namespace

void toOde(const Eigen::Matrix3d& R, dMatrix3 out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[i * 4 + j] = R(i, j);
    out[i * 4 + 3] = 0.0;
  }
}

Eigen::Matrix3d fromOde(const dReal* R) {
  Eigen::Matrix3d M;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M(i, j) = R[i * 4 + j];
  return M;
}

int PhysicsModel::linkIndex(const std::string& name) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == name) return static_cast<int>(i);
  return -1;
}

int PhysicsModel::jointIndex(const std::string& name) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

double PhysicsModel::totalMass() const {
  double m = 0.0;
  for (const auto& b : bodies) m += b.mass;
  return m;
}

namespace {

/// Link `l`'s own entry (name, parent link `parent`, mass, centre of mass and inertia in its
/// frame); its joint, body and pose in the body are set by the caller.
Link ownLink(const urdf::Link& l, int parent) {
  Link link;
  link.name = l.name;
  link.parent = parent;
  if (l.inertial) {
    const auto& in = *l.inertial;
    const Eigen::Isometry3d T = toIso(in.origin);
    link.mass = in.mass;
    link.com = T.translation();
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    link.inertia = T.linear() * I * T.linear().transpose();
  }
  return link;
}

/// The joint above link `l` (stored as link `self`): its origin into `*link`, and when it moves
/// a Joint in `m->joints` (`*movable`); false with `*err` for a zero axis or an unsupported type.
bool readParentJoint(const urdf::Link& l, int self, PhysicsModel* m, Link* link, bool* movable, std::string* err) {
  const auto& j = *l.parent_joint;
  link->origin = toIso(j.parent_to_joint_origin_transform);
  if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
    *movable = true;
    Joint jj;
    jj.name = j.name;
    jj.child_link = self;
    jj.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
    if (jj.axis.norm() < 1e-9) {
      *err = "joint " + j.name + " has a zero axis";
      return false;
    }
    jj.axis.normalize();
    if (j.type == urdf::Joint::REVOLUTE && j.limits) {
      jj.lower = j.limits->lower;
      jj.upper = j.limits->upper;
    }
    if (j.limits) {
      jj.effort = j.limits->effort;
      jj.velocity = j.limits->velocity;
    }
    link->joint = static_cast<int>(m->joints.size());
    m->joints.push_back(jj);
  } else if (j.type != urdf::Joint::FIXED) {
    *err = "joint " + j.name + ": only revolute, continuous and fixed joints are supported";
    return false;
  }
  return true;
}

/// A collision mesh `g` of link `link_name` (which collides only as meshes) as its bounding box
/// into `*s` (posed in the collision's frame), with a line in `m->notes`; false with `*err` when
/// the mesh cannot be read.
bool meshAsBox(const urdf::Geometry& g, const std::string& link_name, const std::string& urdf_dir, Shape* s,
               PhysicsModel* m, std::string* err) {
  std::string name = "(not a mesh)", why = "urdfdom gives no mesh for it";
  MeshBox box;
  bool ok = false;
  if (g.type == urdf::Geometry::MESH) {
    const auto& me = static_cast<const urdf::Mesh&>(g);
    name = me.filename;
    ok = meshBounds(me.filename, Eigen::Vector3d(me.scale.x, me.scale.y, me.scale.z), urdf_dir, &box, &why);
  }
  if (!ok) {
    *err = "link " + link_name + " collides only as a mesh, and its mesh " + name + " cannot be read: " + why + "; " +
           kMeshOnlyAdvice;
    return false;
  }
  s->type = Shape::kBox;
  s->dims = box.size();
  s->pose.translate(box.centre());  // the box's centre in the collision's frame
  m->notes.push_back("link " + link_name + ": " + meshBoxText(name, box));
  return true;
}

/// Link `l`'s collision shapes into its body's (`link`: the link as stored); false with `*err`
/// (meshAsBox()).
bool readCollisions(const urdf::Link& l, const Link& link, const std::string& urdf_dir, PhysicsModel* m,
                    std::string* err) {
  // Meshes: a link's boxes, spheres and cylinders are used and its meshes ignored; a link that
  // collides only as meshes collides as their bounding boxes (ODE's trimesh collisions are not
  // used here).
  bool primitive = false;
  for (const auto& c : l.collision_array) {
    if (!c || !c->geometry) continue;
    const int t = c->geometry->type;
    primitive |= t == urdf::Geometry::BOX || t == urdf::Geometry::SPHERE || t == urdf::Geometry::CYLINDER;
  }
  for (const auto& c : l.collision_array) {
    if (!c || !c->geometry) continue;
    const auto& g = c->geometry;
    Shape s;
    s.pose = link.in_body * toIso(c->origin);
    if (g->type == urdf::Geometry::BOX) {
      const auto& bx = static_cast<const urdf::Box&>(*g);
      s.type = Shape::kBox;
      s.dims = Eigen::Vector3d(bx.dim.x, bx.dim.y, bx.dim.z);
    } else if (g->type == urdf::Geometry::SPHERE) {
      s.type = Shape::kSphere;
      s.dims.x() = static_cast<const urdf::Sphere&>(*g).radius;
    } else if (g->type == urdf::Geometry::CYLINDER) {
      const auto& cy = static_cast<const urdf::Cylinder&>(*g);
      s.type = Shape::kCylinder;
      s.dims = Eigen::Vector3d(cy.radius, cy.length, 0);
    } else if (primitive) {
      continue;  // a mesh beside the link's primitives
    } else if (!meshAsBox(*g, l.name, urdf_dir, &s, m, err)) {
      return false;
    }
    m->bodies[link.body].shapes.push_back(s);
  }
  return true;
}

/// Stores link `l` (child of link `parent`, -1 for the root) and the tree below it, depth first
/// (parents before their children): its joint, its body (a body of its own when its joint moves,
/// else its parent's), its collisions. Stops at the first error, in `*err`.
void readTree(const urdf::LinkConstSharedPtr& l, int parent, const std::string& urdf_dir, PhysicsModel* m,
              std::string* err) {
  if (!err->empty()) return;
  Link link = ownLink(*l, parent);
  const int self = static_cast<int>(m->links.size());
  bool movable = false;
  if (parent >= 0 && !readParentJoint(*l, self, m, &link, &movable, err)) return;
  if (parent < 0 || movable) {
    Body b;
    b.name = l->name;
    b.root_link = self;
    link.body = static_cast<int>(m->bodies.size());
    m->bodies.push_back(b);
  } else {
    link.body = m->links[parent].body;
    link.in_body = m->links[parent].in_body * link.origin;
  }
  if (!readCollisions(*l, link, urdf_dir, m, err)) return;
  m->links.push_back(link);
  for (const auto& c : l->child_links) readTree(c, self, urdf_dir, m, err);
}

/// Lumps each body's links' masses into it (parallel axis theorem); false with `*error` for a
/// body without mass or without a positive definite inertia.
bool lumpBodies(PhysicsModel* m, std::string* error) {
  for (auto& b : m->bodies) {
    double mass = 0.0;
    Eigen::Vector3d mc = Eigen::Vector3d::Zero();
    for (const auto& l : m->links) {
      if (m->bodies[l.body].root_link != b.root_link || l.mass <= 0.0) continue;
      mass += l.mass;
      mc += l.mass * (l.in_body * l.com);
    }
    if (!(mass > 0.0)) {
      *error = "link " + b.name + " (a body of its own) has no mass";
      return false;
    }
    b.mass = mass;
    b.com = mc / mass;
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    for (const auto& l : m->links) {
      if (m->bodies[l.body].root_link != b.root_link || l.mass <= 0.0) continue;
      const Eigen::Matrix3d R = l.in_body.linear();
      const Eigen::Vector3d d = l.in_body * l.com - b.com;
      I += R * l.inertia * R.transpose() + l.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    b.inertia = I;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
    if (!(es.eigenvalues().minCoeff() > 0.0)) {
      *error = "link " + b.name + ": inertia tensor is not positive definite";
      return false;
    }
  }
  return true;
}

}  // namespace

bool PhysicsModel::fromUrdf(const std::string& xml, PhysicsModel* out, std::string* error, const std::string& urdf_dir) {
  if (xml.find("<robot") == std::string::npos) {
    *error = "robot_description is not a URDF (no <robot> element)";
    return false;
  }
  // urdfdom reports its own errors through console_bridge; the caller prints one line instead.
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model || !model->getRoot()) {
    *error = "robot_description could not be parsed as URDF (urdfdom rejected it)";
    return false;
  }
  PhysicsModel m;
  std::string err;
  readTree(model->getRoot(), -1, urdf_dir, &m, &err);
  if (!err.empty()) {
    *error = err;
    return false;
  }
  if (!lumpBodies(&m, error)) return false;
  for (auto& j : m.joints) {
    j.child_body = m.links[j.child_link].body;
    j.parent_body = m.links[m.links[j.child_link].parent].body;
  }
  *out = std::move(m);
  return true;
}

void PhysicsModel::forwardKinematics(const std::vector<double>& q, const Eigen::Isometry3d& root,
                                   std::vector<Eigen::Isometry3d>* poses) const {
  poses->resize(links.size());
  for (size_t i = 0; i < links.size(); ++i) {
    const Link& l = links[i];
    if (l.parent < 0) {
      (*poses)[i] = root;
      continue;
    }
    Eigen::Isometry3d T = (*poses)[l.parent] * l.origin;
    if (l.joint >= 0) T.rotate(Eigen::AngleAxisd(q[l.joint], joints[l.joint].axis));
    (*poses)[i] = T;
  }
}

std::vector<int> legOfBodies(const PhysicsModel& m, const std::array<std::string, 2>& leg_root) {
  std::vector<int> link_leg(m.links.size(), -1);
  for (int s = 0; s < 2; ++s) {
    const int j = leg_root[s].empty() ? -1 : m.jointIndex(leg_root[s]);
    if (j >= 0) link_leg[m.joints[j].child_link] = s;
  }
  for (size_t i = 0; i < m.links.size(); ++i)  // parents first: a link inherits its parent's leg
    if (link_leg[i] < 0 && m.links[i].parent >= 0) link_leg[i] = link_leg[m.links[i].parent];
  std::vector<int> body_leg(m.bodies.size(), -1);
  for (size_t b = 0; b < m.bodies.size(); ++b) body_leg[b] = link_leg[m.bodies[b].root_link];
  return body_leg;
}

OdeRobot buildOdeRobot(const PhysicsModel& m, dWorldID world, dSpaceID space,
                       const std::vector<JointDrive>& drives, const DriveModel& model,
                       const std::vector<int>& body_leg, double stop_erp, double stop_cfm) {
  OdeRobot r;
  std::vector<Eigen::Isometry3d> poses;
  m.forwardKinematics(std::vector<double>(m.joints.size(), 0.0), Eigen::Isometry3d::Identity(), &poses);
  std::vector<Eigen::Matrix3d> inertia(m.bodies.size());
  std::vector<double> mass(m.bodies.size());
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    inertia[b] = m.bodies[b].inertia;
    mass[b] = m.bodies[b].mass;
  }
  auto geared = [&](size_t j) { return model.rotor && (drives[j].armature > 0.0 || drives[j].backlash > 0.0); };
  for (size_t j = 0; j < m.joints.size(); ++j) {
    const Joint& jt = m.joints[j];
    if (geared(j)) {
      mass[jt.parent_body] -= model.rotor_mass;  // the rotor's mass is part of the parent link
    } else if (!model.rotor) {
      // The approximation: armature about the child's absolute rotation.
      const Eigen::Vector3d n = m.links[jt.child_link].in_body.linear() * jt.axis;
      inertia[jt.child_body] += drives[j].armature * n * n.transpose();
    }
  }
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    const Body& bd = m.bodies[b];
    dBodyID id = dBodyCreate(world);
    dMass dm;
    const Eigen::Matrix3d& I = inertia[b];
    dMassSetParameters(&dm, mass[b], 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
    dBodySetMass(id, &dm);
    const Eigen::Isometry3d& T = poses[bd.root_link];
    const Eigen::Vector3d p = T * bd.com;
    dBodySetPosition(id, p.x(), p.y(), p.z());
    dMatrix3 R;
    toOde(T.linear(), R);
    dBodySetRotation(id, R);
    r.bodies.push_back(id);
    unsigned long cat = kCatBody, coll = kCatWorld;
    const int leg = b < body_leg.size() ? body_leg[b] : -1;
    if (leg == 1) cat = kCatLeftLeg, coll = kCatWorld | kCatRightLeg;
    if (leg == 0) cat = kCatRightLeg, coll = kCatWorld | kCatLeftLeg;
    for (const Shape& s : bd.shapes) {
      dGeomID g = nullptr;
      if (s.type == Shape::kBox) g = dCreateBox(space, s.dims.x(), s.dims.y(), s.dims.z());
      if (s.type == Shape::kSphere) g = dCreateSphere(space, s.dims.x());
      if (s.type == Shape::kCylinder) g = dCreateCylinder(space, s.dims.x(), s.dims.y());
      dGeomSetBody(g, id);
      const Eigen::Vector3d o = s.pose.translation() - bd.com;  // body frame = root link axes at com
      dGeomSetOffsetPosition(g, o.x(), o.y(), o.z());
      dMatrix3 Rg;
      toOde(s.pose.linear(), Rg);
      dGeomSetOffsetRotation(g, Rg);
      dGeomSetCategoryBits(g, cat);
      dGeomSetCollideBits(g, coll);
      dGeomSetData(g, reinterpret_cast<void*>(static_cast<std::uintptr_t>(b + 1)));
      r.geoms.push_back(g);
    }
  }
  r.rotors.resize(m.joints.size());
  for (size_t j = 0; j < m.joints.size(); ++j) {
    const Joint& jt = m.joints[j];
    dJointID h = dJointCreateHinge(world, nullptr);
    dJointAttach(h, r.bodies[jt.child_body], r.bodies[jt.parent_body]);
    const Eigen::Isometry3d& T = poses[jt.child_link];
    const Eigen::Vector3d a = T.translation(), ax = T.linear() * jt.axis;
    dJointSetHingeAnchor(h, a.x(), a.y(), a.z());
    dJointSetHingeAxis(h, ax.x(), ax.y(), ax.z());
    if (jt.lower > -1e8) {
      dJointSetHingeParam(h, dParamLoStop, jt.lower);
      dJointSetHingeParam(h, dParamHiStop, jt.upper);
      dJointSetHingeParam(h, dParamStopERP, stop_erp);
      dJointSetHingeParam(h, dParamStopCFM, stop_cfm);
    }
    dJointSetHingeParam(h, dParamVel, 0.0);
    dJointSetHingeParam(h, dParamFMax, drives[j].coulomb);
    r.joints.push_back(h);
    if (!geared(j)) continue;

    // The rotor: on the parent body's centre of mass when that is off the joint axis (then the
    // parent's mass moves into it without shifting the centre of mass), else 2 cm beside the axis.
    const Body& P = m.bodies[jt.parent_body];
    const Eigen::Isometry3d& TP = poses[P.root_link];
    const Eigen::Vector3d pc = TP * P.com;
    Eigen::Vector3d off = (pc - a) - (pc - a).dot(ax) * ax;
    Eigen::Vector3d A = pc;
    if (off.norm() < 0.01) {
      Eigen::Vector3d e = ax.cross(Eigen::Vector3d::UnitX());
      if (e.norm() < 0.5) e = ax.cross(Eigen::Vector3d::UnitY());
      A = a + 0.02 * e.normalized();
      off = A - a;
    }
    OdeRotor& rot = r.rotors[j];
    rot.ratio = model.ratio;
    rot.parent_body = jt.parent_body;
    rot.body = dBodyCreate(world);
    dMass dm;
    const double Jr = std::max(drives[j].armature, 1e-6) / (model.ratio * model.ratio);
    dMassSetParameters(&dm, model.rotor_mass, 0, 0, 0, Jr, Jr, Jr, 0, 0, 0);
    dBodySetMass(rot.body, &dm);
    dBodySetPosition(rot.body, A.x(), A.y(), A.z());
    dMatrix3 R;
    toOde(TP.linear(), R);
    dBodySetRotation(rot.body, R);
    rot.in_parent = Eigen::Isometry3d::Identity();
    rot.in_parent.translation() = TP.linear().transpose() * (A - pc);
    // Parallel-axes gears turn opposite ways: the rotor hinge's axis is -axis, so that its rate
    // is +ratio x the joint's and a torque t on it acts as ratio x t at the joint.
    rot.hinge = dJointCreateHinge(world, nullptr);
    dJointAttach(rot.hinge, rot.body, r.bodies[jt.parent_body]);
    dJointSetHingeAnchor(rot.hinge, A.x(), A.y(), A.z());
    dJointSetHingeAxis(rot.hinge, -ax.x(), -ax.y(), -ax.z());
    // ODE's transmission (parallel axes): the mesh point divides the baseline rotor -> joint axis
    // so that r_rotor / r_joint = its "ratio"; the tangential speeds are equal, so the rotor turns
    // 1 / ratio times the joint's speed. The mesh is free while |r0 phi0 + r1 phi1| <= backlash:
    // a play of 2 backlash / r_joint at the joint.
    rot.gear = dJointCreateTransmission(world, nullptr);
    dJointAttach(rot.gear, rot.body, r.bodies[jt.child_body]);
    dJointSetTransmissionMode(rot.gear, dTransmissionParallelAxes);
    dJointSetTransmissionRatio(rot.gear, 1.0 / model.ratio);
    dJointSetTransmissionAnchor1(rot.gear, A.x(), A.y(), A.z());
    dJointSetTransmissionAnchor2(rot.gear, a.x(), a.y(), a.z());
    dJointSetTransmissionAxis(rot.gear, ax.x(), ax.y(), ax.z());
    const double r_joint = off.norm() * model.ratio / (1.0 + model.ratio);
    dJointSetTransmissionBacklash(rot.gear, 0.5 * drives[j].backlash * r_joint);
    dJointSetTransmissionParam(rot.gear, dParamERP, model.gear_erp);
    dJointSetTransmissionParam(rot.gear, dParamCFM, model.gear_cfm);
  }
  return r;
}

void placeOdeRobot(const PhysicsModel& m, const OdeRobot& r, const std::vector<Eigen::Isometry3d>& poses) {
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    const Body& bd = m.bodies[b];
    const Eigen::Isometry3d& T = poses[bd.root_link];
    const Eigen::Vector3d p = T * bd.com;
    dBodySetPosition(r.bodies[b], p.x(), p.y(), p.z());
    dMatrix3 R;
    toOde(T.linear(), R);
    dBodySetRotation(r.bodies[b], R);
    dBodySetLinearVel(r.bodies[b], 0, 0, 0);
    dBodySetAngularVel(r.bodies[b], 0, 0, 0);
  }
  for (const OdeRotor& rot : r.rotors) {
    if (!rot.body) continue;
    const Body& P = m.bodies[rot.parent_body];
    Eigen::Isometry3d TP = poses[P.root_link];
    TP.translation() = TP * P.com;
    const Eigen::Isometry3d T = TP * rot.in_parent;
    dBodySetPosition(rot.body, T.translation().x(), T.translation().y(), T.translation().z());
    dMatrix3 R;
    toOde(T.linear(), R);
    dBodySetRotation(rot.body, R);
    dBodySetLinearVel(rot.body, 0, 0, 0);
    dBodySetAngularVel(rot.body, 0, 0, 0);
  }
}

}  // namespace sim
}  // namespace omni_gait
