#include "simulator.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace omni_gait {
namespace sim {
namespace {

constexpr int kMaxPushes = 16;

// ODE calls these on internal errors; by default they abort(). Throwing lets step() recover by
// rebuilding the world (a blow-up must never crash the node).
void odeFatal(int num, const char* msg, va_list ap) {
  char buf[256];
  std::vsnprintf(buf, sizeof buf, msg, ap);
  throw std::runtime_error("ODE error " + std::to_string(num) + ": " + buf);
}
void odeMessage(int, const char*, va_list) {}

void initOde() {
  static bool done = false;
  if (done) return;
  dInitODE2(0);
  dAllocateODEDataForThread(dAllocateMaskAll);
  dSetErrorHandler(odeFatal);
  dSetDebugHandler(odeFatal);
  dSetMessageHandler(odeMessage);
  done = true;
}

bool finite3(const dReal* v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

Eigen::Isometry3d bodyPose(dBodyID b) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const dReal* p = dBodyGetPosition(b);
  T.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  T.linear() = fromOde(dBodyGetRotation(b));
  return T;
}

}  // namespace

std::unique_ptr<Simulator> Simulator::create(const std::string& urdf_xml, const JointRoles& roles,
                                             const SimConfig& sim, const ServoConfig& servos, std::string* error,
                                             const std::string& urdf_dir) {
  initOde();
  std::unique_ptr<Simulator> s(new Simulator());
  if (!PhysicsModel::fromUrdf(urdf_xml, &s->model_, error, urdf_dir)) return nullptr;
  const SimConfig& c = sim;
  auto bad = [](double v, double lo, double hi) { return !(std::isfinite(v) && v >= lo && v <= hi); };
  const char* what = nullptr;
  if (bad(c.physics_dt, 1e-5, 0.01)) what = "physics_dt (1e-5..0.01 s)";
  else if (bad(c.gravity, 0, 100)) what = "gravity (0..100 m/s^2)";
  else if (bad(c.floor_tilt_x, -0.2, 0.2) || bad(c.floor_tilt_y, -0.2, 0.2)) what = "floor_tilt_x, floor_tilt_y (-0.2..0.2 rad)";
  else if (c.solver != "quick" && c.solver != "step") what = "solver (quick or step)";
  else if (bad(c.iterations, 1, 10000)) what = "iterations (1..10000)";
  else if (bad(c.sor, 0.1, 2.0)) what = "sor (0.1..2)";
  else if (bad(c.erp, 0, 1) || bad(c.stop_erp, 0, 1) || bad(c.contact_erp, 0, 1)) what = "erp, stop_erp, contact_erp (0..1)";
  else if (bad(c.cfm, 0, 1) || bad(c.stop_cfm, 0, 1) || bad(c.contact_cfm, 0, 1)) what = "cfm, stop_cfm, contact_cfm (0..1)";
  else if (bad(c.mu, 0, 100)) what = "mu (0..100)";
  else if (bad(c.bounce, 0, 1)) what = "bounce (0..1)";
  else if (bad(c.max_contacts, 1, 64)) what = "max_contacts (1..64)";
  else if (bad(c.anchor_erp, 0, 1)) what = "anchor_erp (0..1)";
  else if (bad(c.anchor_max_slip, 0, 0.01)) what = "anchor_max_slip (0..0.01 m)";
  else if (!(c.rotor_ratio == 0 || (c.rotor_ratio >= 1 && c.rotor_ratio <= 1000))) what = "rotor_ratio (0, or 1..1000)";
  else if (bad(c.rotor_mass, 1e-6, 1)) what = "rotor_mass (1e-6..1 kg)";
  else if (bad(c.gear_erp, 0, 1) || bad(c.gear_cfm, 0, 1)) what = "gear_erp, gear_cfm (0..1)";
  else if (bad(c.imu_filter, 0, 1)) what = "imu_filter (0..1 s)";
  else if (bad(c.surface_layer, 0, 0.1)) what = "surface_layer (0..0.1 m)";
  else if (bad(c.max_correcting_vel, 0, 1e3)) what = "max_correcting_vel (0..1000 m/s)";
  else if (bad(c.start_clearance, 0, 1)) what = "start_clearance (0..1 m)";
  else if (bad(c.max_push_impulse, 0, 1000)) what = "max_push_impulse (0..1000 N s)";
  else if (bad(c.friction_speed, 0, 10)) what = "friction_speed (0..10 rad/s)";
  else if (bad(c.fall_tilt, 0, M_PI) || bad(c.fall_height_ratio, 0, 1)) what = "fall_tilt (0..pi), fall_height_ratio (0..1)";
  if (what) {
    *error = std::string("invalid simulator parameter ") + what;
    return nullptr;
  }
  s->config_ = sim;
  s->servo_config_ = servos;
  const int n = s->numJoints();
  s->start_q_.assign(n, 0.0);
  for (const auto& kv : sim.start_positions) {
    const int j = s->jointIndex(kv.first);
    if (j < 0) {
      *error = "start_positions: unknown joint '" + kv.first + "'";
      return nullptr;
    }
    s->start_q_[j] = kv.second;
  }
  for (const auto& kv : servos.joints) {
    if (s->jointIndex(kv.first) < 0) {
      *error = "servo config: joints/" + kv.first + ": the URDF has no joint '" + kv.first +
               "' (joints: takes URDF joint names; settings by role go under roles: " + jointRoleList() + ")";
      return nullptr;
    }
  }
  for (const auto& kv : roles.role) {
    if (s->jointIndex(kv.first) < 0) {
      *error = "joint roles: the URDF has no joint '" + kv.first + "'";
      return nullptr;
    }
  }
  s->role_.assign(n, std::string());
  for (int j = 0; j < n; ++j) {
    auto it = roles.role.find(s->jointName(j));
    if (it != roles.role.end()) s->role_[j] = it->second;
  }
  s->body_leg_ = legOfBodies(s->model_, roles.leg_root);
  s->servo_params_.resize(n);
  s->servos_.resize(n);
  for (int j = 0; j < n; ++j) {
    if (!servos.paramsFor(s->jointName(j), s->role_[j], &s->servo_params_[j], error)) return nullptr;
    if (const char* p = invalidServoParam(s->servo_params_[j])) {
      *error = "servo " + s->jointName(j) + ": invalid " + p;
      return nullptr;
    }
  }
  s->torque_.assign(n, 0.0);
  s->target_lo_.resize(n);
  s->target_hi_.resize(n);
  for (int j = 0; j < n; ++j) {
    const Joint& jt = s->model_.joints[j];
    const bool limited = jt.lower > -1e8;
    s->target_lo_[j] = limited ? jt.lower : -2.0 * M_PI;
    s->target_hi_[j] = limited ? jt.upper : 2.0 * M_PI;
  }
  s->pushes_.reserve(kMaxPushes);
  s->state_.position.assign(n, 0.0);
  s->state_.velocity.assign(n, 0.0);
  s->state_.effort.assign(n, 0.0);
  try {
    if (!s->build(error)) return nullptr;
  } catch (const std::exception& e) {
    *error = e.what();
    return nullptr;
  }
  return s;
}

Simulator::~Simulator() { destroyWorld(); }

void Simulator::destroyWorld() {
  contacts_.reset();
  if (space_) dSpaceDestroy(space_);  // destroys the geoms in it
  if (world_) dWorldDestroy(world_);  // destroys bodies and joints
  space_ = nullptr;
  world_ = nullptr;
  world_geoms_.clear();
  robot_ = OdeRobot{};
}

bool Simulator::build(std::string* error) {
  destroyWorld();
  const SimConfig& c = config_;
  rand_state_ = static_cast<unsigned long>(c.seed);
  world_ = dWorldCreate();
  // A floor turned right-handed by floor_tilt_x about x, then floor_tilt_y about y, simulated in
  // the floor's frame with the gravity turned back (the same physics for an infinite plane; the
  // obstacles and the start pose are level with the floor): g = -g Ry(-ty) Rx(-tx) z.
  const Eigen::Vector3d g = -c.gravity * (Eigen::AngleAxisd(-c.floor_tilt_y, Eigen::Vector3d::UnitY()) *
                                          Eigen::AngleAxisd(-c.floor_tilt_x, Eigen::Vector3d::UnitX()))
                                             .toRotationMatrix().col(2);
  dWorldSetGravity(world_, g.x(), g.y(), g.z());
  // The IMU's frame of reference is gravity's: the level frame is the floor's turned back,
  // level_from_world = Rx(tx) Ry(ty) (it takes g to -g z). Level: exactly the old arithmetic.
  level_ = c.floor_tilt_x == 0.0 && c.floor_tilt_y == 0.0;
  rest_specific_force_ = level_ ? Eigen::Vector3d(0, 0, c.gravity) : Eigen::Vector3d(-g);
  level_from_world_ = (Eigen::AngleAxisd(c.floor_tilt_x, Eigen::Vector3d::UnitX()) *
                       Eigen::AngleAxisd(c.floor_tilt_y, Eigen::Vector3d::UnitY()))
                          .toRotationMatrix();
  dWorldSetERP(world_, c.erp);
  dWorldSetCFM(world_, c.cfm);
  dWorldSetQuickStepNumIterations(world_, static_cast<int>(c.iterations));
  dWorldSetQuickStepW(world_, c.sor);
  dWorldSetContactSurfaceLayer(world_, c.surface_layer);
  dWorldSetContactMaxCorrectingVel(world_, c.max_correcting_vel);
  dWorldSetAutoDisableFlag(world_, 0);
  space_ = dSimpleSpaceCreate(nullptr);

  dGeomID ground = dCreatePlane(space_, 0, 0, 1, 0);
  world_geoms_.push_back(ground);
  for (const Obstacle& o : c.obstacles) {
    for (double v : o.size)
      if (!(v > 0 && std::isfinite(v))) {
        *error = "obstacle " + o.name + ": size must be positive";
        return false;
      }
    dGeomID g = dCreateBox(space_, o.size[0], o.size[1], o.size[2]);
    dGeomSetPosition(g, o.pose[0], o.pose[1], o.pose[2]);
    dMatrix3 R;
    toOde((Eigen::AngleAxisd(o.pose[5], Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(o.pose[4], Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(o.pose[3], Eigen::Vector3d::UnitX())).toRotationMatrix(), R);
    dGeomSetRotation(g, R);
    world_geoms_.push_back(g);
  }
  for (dGeomID g : world_geoms_) {
    dGeomSetCategoryBits(g, kCatWorld);
    dGeomSetCollideBits(g, ~0ul);
  }

  const int n = numJoints();
  std::vector<JointDrive> drives(n);
  for (int j = 0; j < n; ++j) {
    drives[j].armature = servo_params_[j].armature;
    drives[j].coulomb = c.friction_speed > 0.0 ? 0.0 : servo_params_[j].coulomb_friction;
    drives[j].backlash = servo_params_[j].backlash;
  }
  DriveModel dm;
  dm.rotor = c.rotor_ratio > 0.0;
  dm.ratio = c.rotor_ratio > 0.0 ? c.rotor_ratio : 1.0;
  dm.rotor_mass = c.rotor_mass;
  dm.gear_erp = c.gear_erp;
  dm.gear_cfm = c.gear_cfm;
  robot_ = buildOdeRobot(model_, world_, space_, drives, dm, body_leg_, c.stop_erp, c.stop_cfm);

  // Start pose: joints at start_q_, then the robot lowered until its lowest point is
  // start_clearance above the ground.
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
  root.translation() = Eigen::Vector3d(c.start_x, c.start_y, 2.0);
  root.rotate(Eigen::AngleAxisd(c.start_yaw, Eigen::Vector3d::UnitZ()));
  std::vector<Eigen::Isometry3d> poses;
  model_.forwardKinematics(start_q_, root, &poses);
  placeOdeRobot(model_, robot_, poses);
  // Lowest shift that keeps every robot geom's box start_clearance above the floor and above the
  // top of every obstacle under it.
  double dz = -1e9;
  for (dGeomID g : robot_.geoms) {
    dReal a[6];
    dGeomGetAABB(g, a);
    double support = 0.0;  // the floor
    for (size_t k = 1; k < world_geoms_.size(); ++k) {
      dReal o[6];
      dGeomGetAABB(world_geoms_[k], o);
      if (o[0] < a[1] && a[0] < o[1] && o[2] < a[3] && a[2] < o[3] && o[5] < 2.0) support = std::max<double>(support, o[5]);
    }
    dz = std::max(dz, support + c.start_clearance - a[4]);
  }
  root.translation().z() += dz;
  model_.forwardKinematics(start_q_, root, &poses);
  placeOdeRobot(model_, robot_, poses);

  ContactParams cp;
  cp.mu = c.mu;
  cp.soft_erp = c.contact_erp;
  cp.soft_cfm = c.contact_cfm;
  cp.bounce = c.bounce;
  cp.max_contacts = static_cast<int>(c.max_contacts);
  cp.anchor_erp = c.anchor_erp;
  cp.anchor_max_slip = c.anchor_max_slip;
  cp.dt = c.physics_dt;
  contacts_.reset(new Contacts(world_, cp));

  for (int j = 0; j < n; ++j) {
    servos_[j].configure(servo_params_[j], c.physics_dt, start_q_[j], !robot_.rotors[j].body);
    servos_[j].setTorqueEnabled(torque_on_ && servo_params_[j].torque_enabled);
  }
  pushes_.clear();
  const Body& b0 = model_.bodies[0];
  base_in_body_ = Eigen::Isometry3d::Identity();
  base_in_body_.translation() = -b0.com;
  state_.standing_height = root.translation().z();  // above the floor, or the board it stands on
  state_.contacts = 0;
  prev_base_vel_.setZero();
  imu_acc_ = rest_specific_force_;
  return true;
}

void Simulator::setTorqueEnabled(bool on) {
  torque_on_ = on;
  for (int j = 0; j < numJoints(); ++j) servos_[j].setTorqueEnabled(on && servo_params_[j].torque_enabled);
}

void Simulator::reset() {
  std::string error;
  build(&error);  // the configuration was valid at create(): cannot fail now
  ++state_.resets;
  blown_up_ = false;
  blowup_streak_ = 0;
  state_.stopped = false;
  state_.fallen = false;
  state_.fall_reason = "";
}

bool Simulator::push(const std::string& link, const Eigen::Vector3d& impulse, double duration,
                     std::string* error) {
  const int l = model_.linkIndex(link);
  if (l < 0) {
    *error = "unknown link '" + link + "'";
    return false;
  }
  if (!impulse.allFinite()) {
    *error = "impulse must be finite";
    return false;
  }
  if (impulse.norm() > config_.max_push_impulse) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "impulse %.4g N s exceeds max_push_impulse %.4g N s", impulse.norm(),
                  config_.max_push_impulse);
    *error = buf;
    return false;
  }
  if (!std::isfinite(duration) || duration < 0.0 || duration > 10.0) {
    *error = "duration must be in [0, 10] s";
    return false;
  }
  if (static_cast<int>(pushes_.size()) >= kMaxPushes) {
    *error = "too many pushes at once";
    return false;
  }
  const Link& lk = model_.links[l];
  Push p;
  p.body = lk.body;
  p.point = lk.in_body * (lk.mass > 0 ? lk.com : Eigen::Vector3d::Zero()) - model_.bodies[lk.body].com;
  p.steps_left = std::max(1, static_cast<int>(std::lround(duration / dt())));
  p.force = impulse / (p.steps_left * dt());
  pushes_.push_back(p);
  return true;
}

StepResult Simulator::step() {
  if (state_.stopped) {
    ++state_.steps;
    state_.time = static_cast<double>(state_.steps) * config_.physics_dt;
    return StepResult::kStopped;
  }
  const int n = numJoints();
  bool ok = true;
  try {
    for (int j = 0; j < n; ++j) {
      // The servo's motor drives the rotor (or, without one, the joint); gear friction acts on
      // the output: viscous explicitly, Coulomb (growing with the motor torque) as ODE friction.
      dJointID h = robot_.joints[j];
      const OdeRotor& rot = robot_.rotors[j];
      const double w = dJointGetHingeAngleRate(h);
      const double w_motor = rot.body ? dJointGetHingeAngleRate(rot.hinge) / rot.ratio
                                      : std::numeric_limits<double>::quiet_NaN();
      const double tau = servos_[j].update(dJointGetHingeAngle(h), w, w_motor);
      const double viscous = -servos_[j].params().viscous_friction * w;
      torque_[j] = tau;
      if (!std::isfinite(tau) || !std::isfinite(viscous)) {
        ok = false;
        continue;
      }
      // Coulomb friction: an ODE friction row (exact stiction), or with friction_speed > 0 an
      // explicit regularized friction -c sat(w / friction_speed) (no bounded row in the LCP).
      double coulomb = 0.0;
      if (config_.friction_speed > 0.0) {
        const double c = servos_[j].coulombLimit();
        coulomb = -c * std::clamp(w / config_.friction_speed, -1.0, 1.0);
      } else {
        dJointSetHingeParam(h, dParamFMax, servos_[j].coulombLimit());
      }
      if (rot.body) {
        dJointAddHingeTorque(rot.hinge, tau / rot.ratio);
        dJointAddHingeTorque(h, viscous + coulomb);
      } else {
        dJointAddHingeTorque(h, tau + viscous + coulomb);
      }
    }
    for (size_t i = 0; i < pushes_.size();) {
      Push& p = pushes_[i];
      dBodyID b = robot_.bodies[p.body];
      dBodyAddForceAtRelPos(b, p.force.x(), p.force.y(), p.force.z(), p.point.x(), p.point.y(), p.point.z());
      if (--p.steps_left <= 0) {
        pushes_[i] = pushes_.back();
        pushes_.pop_back();
      } else {
        ++i;
      }
    }
    contacts_->update(space_);
    dRandSetSeed(rand_state_);  // ODE's random generator is global: keep one per simulator
    if (config_.solver[0] == 's') dWorldStep(world_, config_.physics_dt);
    else dWorldQuickStep(world_, config_.physics_dt);
    rand_state_ = dRandGetSeed();
  } catch (const std::exception&) {
    ok = false;
  }
  ++state_.steps;
  state_.time = static_cast<double>(state_.steps) * config_.physics_dt;
  if (!ok || !finiteState()) {
    // A blow-up is a fall: the world is rebuilt (the state cannot go on), the fall stays until
    // reset(), and after kMaxBlowUps in a row the physics stops.
    ++state_.blowups;
    blowup_streak_ = state_.time - last_blowup_time_ < kBlowUpWindow ? blowup_streak_ + 1 : 1;
    last_blowup_time_ = state_.time;
    std::string error;
    build(&error);  // valid at create(): cannot fail now
    blown_up_ = true;
    state_.fallen = true;
    state_.fall_reason = "physics blow-up";
    if (blowup_streak_ >= kMaxBlowUps) state_.stopped = true;
    return StepResult::kBlowUp;
  }
  state_.contacts = contacts_->count();
  // Trunk: IMU specific force from the velocity change of base_link's origin, and the fall check.
  dBodyID b0 = robot_.bodies[0];
  const Eigen::Isometry3d T = bodyPose(b0) * base_in_body_;
  dVector3 v;
  dBodyGetRelPointVel(b0, base_in_body_.translation().x(), base_in_body_.translation().y(),
                      base_in_body_.translation().z(), v);
  const Eigen::Vector3d vel(v[0], v[1], v[2]);
  const Eigen::Vector3d acc = (vel - prev_base_vel_) / config_.physics_dt + rest_specific_force_;  // a - g
  prev_base_vel_ = vel;
  // The IMU's low-pass (first order, time constant imu_filter), as the accelerometer's own DLPF.
  const double k = config_.physics_dt / (config_.imu_filter + config_.physics_dt);
  imu_acc_ += k * (acc - imu_acc_);
  state_.imu_linear_acceleration = T.linear().transpose() * imu_acc_;
  const double tilt = std::acos(std::clamp(T.linear()(2, 2), -1.0, 1.0));
  const bool tilted = tilt > config_.fall_tilt;
  const bool low = T.translation().z() < config_.fall_height_ratio * state_.standing_height;
  state_.fallen = blown_up_ || tilted || low;
  state_.fall_reason = blown_up_ ? "physics blow-up" : tilted ? "tilt" : low ? "height" : "";
  return StepResult::kOk;
}

bool Simulator::finiteState() const {
  for (dBodyID b : robot_.bodies) {
    if (!finite3(dBodyGetPosition(b)) || !finite3(dBodyGetLinearVel(b)) || !finite3(dBodyGetAngularVel(b)))
      return false;
    const dReal* q = dBodyGetQuaternion(b);
    if (!std::isfinite(q[0]) || !finite3(q + 1)) return false;
    const dReal* v = dBodyGetLinearVel(b);
    if (std::fabs(v[0]) + std::fabs(v[1]) + std::fabs(v[2]) > 1e3) return false;  // 1 km/s: diverged
  }
  for (const OdeRotor& r : robot_.rotors) {
    if (!r.body) continue;
    if (!finite3(dBodyGetAngularVel(r.body))) return false;
    const dReal* w = dBodyGetAngularVel(r.body);
    if (std::fabs(w[0]) + std::fabs(w[1]) + std::fabs(w[2]) > 1e5) return false;  // diverged
  }
  return true;
}

const SimState& Simulator::state() {
  for (int j = 0; j < numJoints(); ++j) {
    dJointID h = robot_.joints[j];
    state_.position[j] = servos_[j].measure(dJointGetHingeAngle(h));
    state_.velocity[j] = dJointGetHingeAngleRate(h);
    state_.effort[j] = servos_[j].motorTorqueNow();
  }
  dBodyID b0 = robot_.bodies[0];
  state_.base = bodyPose(b0) * base_in_body_;
  state_.imu_orientation = level_ ? state_.base.linear() : Eigen::Matrix3d(level_from_world_ * state_.base.linear());
  dVector3 v;
  dBodyGetRelPointVel(b0, base_in_body_.translation().x(), base_in_body_.translation().y(),
                      base_in_body_.translation().z(), v);
  state_.base_linear_velocity = Eigen::Vector3d(v[0], v[1], v[2]);
  const dReal* w = dBodyGetAngularVel(b0);
  state_.base_angular_velocity = Eigen::Vector3d(w[0], w[1], w[2]);
  return state_;
}

Eigen::Vector3d Simulator::linearMomentum() const {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (size_t b = 0; b < robot_.bodies.size(); ++b) {
    const dReal* v = dBodyGetLinearVel(robot_.bodies[b]);
    p += model_.bodies[b].mass * Eigen::Vector3d(v[0], v[1], v[2]);
  }
  return p;
}

Eigen::Isometry3d Simulator::linkPose(int link) const {
  const Link& l = model_.links[link];
  Eigen::Isometry3d body_from_root = Eigen::Isometry3d::Identity();
  body_from_root.translation() = -model_.bodies[l.body].com;
  return bodyPose(robot_.bodies[l.body]) * body_from_root * l.in_body;
}

}  // namespace sim
}  // namespace omni_gait
