// Python binding (pybind11) of the gait engine, the robot layer and the simulator core: the
// extension module omni_gait._omni_gait behind the Python package python/omni_gait. No ROS: a
// researcher runs and plots the gait in a notebook with numpy.
//
//   eng = GaitEngine("config/nimbro_op_sim.yaml", urdf="urdf/omni_gait.urdf")
//   out = eng.step(0.01, [1, 0, 0], walk=True)      # dict of numpy arrays and numbers
//   sim = Simulator("urdf/omni_gait.urdf", "config/sim.yaml", "config/servo.yaml", start=...)
//   st = sim.step(dict(zip(eng.joint_names, out["targets"])), duration=0.01)
//
//   res = walk_run({"config": "config/nimbro_op_sim.yaml", "segments": [{"velocity": (1, 0, 0), "duration": 5}]})
//   res["trace"]["x"], res["report"]["fell"]                  # numpy arrays by column, report values
//
// The same C++ as gait_pattern and walk_probe, so the numbers are theirs bit for bit. Bad input
// (unknown names, NaN, a bad file) raises ValueError with the tools' one-line message; nothing
// is half-applied.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <initializer_list>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "controller/gait_controller.h"
#include "omni_gait/engine.h"
#include "mesh_bounds.h"
#include "robot/robot_model.h"
#include "simulator.h"
#include "walk_probe_run.h"
#include "yaml_config.h"

namespace py = pybind11;

namespace {

[[noreturn]] void fail(const std::string& msg) { throw py::value_error(msg); }

std::string readFile(const std::string& path, const std::string& what) {
  std::string text, err;
  if (!omni_gait::readTextFile(path, what, &text, &err)) fail(err);
  return text;
}

const char* stateName(omni_gait::MotionState s) {
  switch (s) {
    case omni_gait::MotionState::kHalted: return "halted";
    case omni_gait::MotionState::kStarting: return "starting";
    case omni_gait::MotionState::kWalking: return "walking";
    case omni_gait::MotionState::kStopping: return "stopping";
  }
  return "?";
}

const char* supportName(omni_gait::Support s) {
  switch (s) {
    case omni_gait::Support::kDouble: return "double";
    case omni_gait::Support::kRight: return "right";
    case omni_gait::Support::kLeft: return "left";
  }
  return "?";
}

/// A gait or arm parameter by name into `gait` / `arms`; ValueError naming an unknown one.
void setParam(const std::string& name, double value, omni_gait::GaitConfig* gait, omni_gait::ArmConfig* arms) {
  if (const omni_gait::ParamInfo* p = omni_gait::findGaitParam(name)) {
    gait->*(p->member) = value;
  } else if (const omni_gait::ArmParamInfo* a = omni_gait::findArmParam(name)) {
    arms->*(a->member) = value;
  } else {
    fail("unknown gait parameter '" + name + "'");
  }
}

/// The robot layer's reading of a URDF file and its optional robot description (robot.yaml) into
/// `*model`; returns the URDF text. ValueError with the tools' line on a bad file or robot.
std::string loadRobot(const std::string& urdf, const std::string& robot, omni_gait::robot::RobotModel* model) {
  std::string xml = readFile(urdf, "URDF"), err;
  omni_gait::robot::RobotConfig rc;
  if (!robot.empty() && !omni_gait::robot::loadRobotConfig(robot, &rc, &err)) fail(err);
  std::vector<std::string> notes;
  if (!omni_gait::robot::parseRobot(xml, rc, model, &err, &notes)) fail(urdf + ": " + err);
  return xml;
}

py::array_t<double> vec(const double* v, py::ssize_t n) {
  py::array_t<double> a(n);
  for (py::ssize_t i = 0; i < n; ++i) a.mutable_at(i) = v[i];
  return a;
}

py::array_t<double> vec(const std::vector<double>& v) { return vec(v.data(), static_cast<py::ssize_t>(v.size())); }

Eigen::Vector3d vector3(const std::vector<double>& v, const char* what) {
  if (v.size() != 3) fail(std::string(what) + " must have 3 components, got " + std::to_string(v.size()));
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

/// The command mapping's max_velocity [m/s, m/s, rad/s]: 3 positive finite speeds.
Eigen::Vector3d maxVelocity(const std::vector<double>& v) {
  const Eigen::Vector3d m = vector3(v, "max_velocity");
  for (int i = 0; i < 3; ++i)
    if (!(m[i] > 0.0) || !std::isfinite(m[i])) fail("max_velocity must be positive and finite, got " + std::to_string(m[i]));
  return m;
}

/// A finite command (3).
Eigen::Vector3d command3(const std::vector<double>& v) {
  const Eigen::Vector3d c = vector3(v, "command");
  if (!c.allFinite()) fail("command must be finite");
  return c;
}

std::vector<double> list3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// FeedbackCorrection's values by name, in its order ([rad]; phase_rate [1]).
const char* const kCorrectionNames[omni_gait::FeedbackCorrection::kSize] = {
    "leg_pitch", "leg_roll", "foot_pitch", "foot_roll", "support_foot_pitch", "support_foot_roll",
    "arm_pitch", "arm_roll", "step_sagittal", "step_lateral", "phase_rate", "place_pitch_right",
    "place_roll_right", "place_pitch_left", "place_roll_left", "speed_margin"};

const char* feedbackStatusName(omni_gait::FeedbackStatus s) {
  switch (s) {
    case omni_gait::FeedbackStatus::kDisabled: return "disabled";
    case omni_gait::FeedbackStatus::kOk: return "ok";
    case omni_gait::FeedbackStatus::kNoSignal: return "no signal";
  }
  return "?";
}

py::dict correctionDict(const omni_gait::FeedbackCorrection& c) {
  py::dict d;
  d["active"] = c.active;
  for (int i = 0; i < omni_gait::FeedbackCorrection::kSize; ++i) d[kCorrectionNames[i]] = c[i];
  return d;
}

/// The controller (src/controller/gait_controller.h) with its configuration: the engine, the
/// balance feedback and, given a URDF, the robot layer's joint targets. GaitEngine and
/// GaitController are its two faces.
class PyController {
 public:
  PyController(const std::string& config, const std::string& urdf, const std::string& robot,
               const std::map<std::string, double>& params, bool pure, const std::string& feedback,
               const std::string& reference, const std::vector<double>& max_velocity) {
    std::string err;
    if (!config.empty() && !omni_gait::loadConfigYaml(config, &gait_, &arms_, &err)) fail(err);
    for (const auto& kv : params) setParam(kv.first, kv.second, &gait_, &arms_);
    omni_gait::EngineOptions opt;
    if (!urdf.empty()) {
      loadRobot(urdf, robot, &model_);
      opt = omni_gait::robot::engineOptions(model_, arms_, omni_gait::EngineOptions{}.max_joint_speed);
      layout_ = omni_gait::robot::targetLayout(model_);
    } else {
      if (!robot.empty()) fail("robot= needs urdf=");
      opt.arms = arms_;
    }
    opt.pure = pure;
    omni_gait::FeedbackConfig feedback_cfg;
    if (!feedback.empty() && !omni_gait::loadFeedbackYaml(feedback, &feedback_cfg, &err)) fail(err);
    omni_gait::BalanceFeedback balance(feedback_cfg);  // std::invalid_argument -> ValueError
    if (!reference.empty()) {
      if (feedback.empty()) fail("reference= needs feedback=");
      if (!omni_gait::loadReferenceYaml(reference, &balance.reference(), &err)) fail(err);
    }
    // max_velocity: the robot description's (the default without one) unless given.
    const Eigen::Vector3d mv = max_velocity.empty() ? model_.max_velocity : maxVelocity(max_velocity);
    controller_ = std::make_unique<omni_gait::controller::GaitController>(gait_, opt, balance, layout_, mv);
    engine_ = &controller_->engine();
  }

  /// GaitEngine.step: dt [s], normalized gait velocity V~ (3), walk; no feedback.
  py::dict engineStep(double dt, const std::vector<double>& velocity, bool walk) {
    omni_gait::controller::ControllerInput in;
    in.command = vector3(velocity, "velocity");
    in.si = false;               // V~ as given
    in.walk = walk;              // walk alone decides
    in.walk_on_command = false;
    in.feedback = false;         // open loop
    return outputDict(controller_->step(dt, in));
  }

  /// GaitController.step: gait_node's tick (see the binding's doc string).
  py::dict controllerStep(double dt, const std::vector<double>& command, bool walk, const py::object& imu, bool si,
                          bool walk_on_command, bool feedback) {
    omni_gait::controller::ControllerInput in;
    in.command = vector3(command, "command");
    in.si = si;
    in.walk = walk;
    in.walk_on_command = walk_on_command;
    in.feedback = feedback;
    omni_gait::ImuSample sample;
    if (!imu.is_none()) {
      const auto m = imu.cast<std::map<std::string, std::vector<double>>>();
      for (const auto& kv : m)
        if (kv.first != "orientation" && kv.first != "angular_velocity") fail("imu: unknown key '" + kv.first + "'");
      const auto q = m.find("orientation");
      if (q == m.end() || q->second.size() != 4) fail("imu: orientation (x, y, z, w) is required");
      sample.orientation = Eigen::Quaterniond(q->second[3], q->second[0], q->second[1], q->second[2]);
      const auto w = m.find("angular_velocity");
      sample.has_rate = w != m.end();
      if (sample.has_rate) sample.angular_velocity = vector3(w->second, "imu angular_velocity");
      in.imu = &sample;
    }
    const omni_gait::controller::ControllerOutput& tick = controller_->step(dt, in);
    py::dict d = outputDict(tick);
    d["command"] = vec(tick.input.velocity.data(), 3);
    d["walk"] = tick.input.walk;
    d["correction"] = correctionDict(tick.input.feedback);
    const omni_gait::FeedbackState& fs = tick.feedback;
    py::dict f;
    f["status"] = feedbackStatusName(fs.status);
    f["gate"] = fs.gate;
    f["fade"] = fs.fade;
    f["readiness"] = fs.readiness;
    f["fused_pitch"] = fs.fused.pitch;
    f["fused_roll"] = fs.fused.roll;
    f["rate"] = vec(fs.rate.data(), 2);
    f["reference"] = vec(fs.reference.data(), 4);
    f["confidence"] = fs.confidence;
    f["deviation"] = vec(fs.deviation.data(), 2);
    f["learning"] = fs.learning;
    f["dropouts"] = fs.dropouts;
    f["rejected_samples"] = fs.rejected_samples;
    f["correction"] = correctionDict(fs.correction);
    d["feedback"] = f;
    py::dict o;
    o["x"] = tick.x;
    o["y"] = tick.y;
    o["yaw"] = tick.yaw;
    o["velocity"] = vec(tick.velocity.data(), 3);
    d["odometry"] = o;
    return d;
  }

  /// Validates and slews a change of parameters in (ValueError, nothing applied, when invalid).
  void setParams(const std::map<std::string, double>& params) {
    omni_gait::GaitConfig gait = engine_->targetConfig();
    omni_gait::ArmConfig arms = arms_;
    for (const auto& kv : params) setParam(kv.first, kv.second, &gait, &arms);
    for (const omni_gait::ArmParamInfo& a : omni_gait::armParams())
      if (arms.*(a.member) != arms_.*(a.member)) fail(std::string("arm parameter ") + a.name + " is an engine option: make a new GaitEngine");
    const omni_gait::ConfigError e = engine_->setConfig(gait);
    if (!e.ok()) fail(e.message);
  }

  std::map<std::string, double> config() const {
    std::map<std::string, double> m;
    for (const omni_gait::ParamInfo& p : omni_gait::gaitParams()) m[p.name] = engine_->config().*(p.member);
    for (const omni_gait::ArmParamInfo& a : omni_gait::armParams()) m[a.name] = arms_.*(a.member);
    return m;
  }

  const std::vector<std::string>& jointNames() const { return layout_.names; }
  void reset() { engine_->reset(); }
  double timeScale() const { return engine_->timeScale(); }
  void resetOdometry() { controller_->resetOdometry(); }
  std::vector<double> maxVelocityList() const { return list3(controller_->maxVelocity()); }
  void setMaxVelocity(const std::vector<double>& v) { controller_->setMaxVelocity(maxVelocity(v)); }

 private:
  /// The engine's output of a tick as GaitEngine.step gives it (the targets with a URDF).
  py::dict outputDict(const omni_gait::controller::ControllerOutput& tick) const {
    const omni_gait::GaitOutput& out = tick.gait;
    py::dict d;
    d["tau"] = out.tau;
    d["V"] = vec(out.V.data(), 3);
    d["blend"] = out.blend;
    d["state"] = stateName(out.state);
    d["support"] = supportName(out.support);
    py::array_t<double> legs({2, omni_gait::LegJoints::kSize}), arms({2, omni_gait::ArmJoints::kSize}),
        leg_params({2, 6});
    for (int s = 0; s < 2; ++s) {
      for (int j = 0; j < omni_gait::LegJoints::kSize; ++j) legs.mutable_at(s, j) = out.legs[s][j];
      for (int j = 0; j < omni_gait::ArmJoints::kSize; ++j) arms.mutable_at(s, j) = out.arms[s][j];
      const omni_gait::LegParams& p = out.leg_params[s];
      const double lp[6] = {p.eta, p.leg_roll, p.leg_pitch, p.leg_yaw, p.foot_roll, p.foot_pitch};
      for (int j = 0; j < 6; ++j) leg_params.mutable_at(s, j) = lp[j];
    }
    d["legs"] = legs;
    d["arms"] = arms;
    d["leg_params"] = leg_params;
    d["rejected_inputs"] = out.rejected_inputs;
    if (!layout_.slots.empty()) d["targets"] = vec(tick.targets);
    return d;
  }

  omni_gait::GaitConfig gait_;
  omni_gait::ArmConfig arms_;
  omni_gait::robot::RobotModel model_;
  omni_gait::robot::TargetLayout layout_;
  std::unique_ptr<omni_gait::controller::GaitController> controller_;
  omni_gait::GaitEngine* engine_ = nullptr;  // the controller's
};

/// The engine's face: V~ in, no feedback (GaitEngine).
struct PyGaitEngine : PyController {
  PyGaitEngine(const std::string& config, const std::string& urdf, const std::string& robot,
               const std::map<std::string, double>& params, bool pure)
      : PyController(config, urdf, robot, params, pure, "", "", {}) {}
};

/// gait_node's tick (GaitController).
struct PyGaitController : PyController {
  using PyController::PyController;
};

/// The simulator core with its configuration files.
class PySimulator {
 public:
  PySimulator(const std::string& urdf, const std::string& sim, const std::string& servo, const std::string& robot,
              const std::map<std::string, double>& start, const std::string& preset) {
    std::string err;
    omni_gait::sim::SimConfig sim_cfg;
    omni_gait::sim::ServoConfig servo_cfg;
    if (!sim.empty()) {
      readFile(sim, "sim config");
      if (!omni_gait::sim::loadSimConfig(sim, &sim_cfg, &err)) fail(err);
    }
    if (!servo.empty()) {
      readFile(servo, "servo config");
      if (!omni_gait::sim::loadServoConfig(servo, &servo_cfg, &err)) fail(err);
    }
    if (!preset.empty()) {
      if (!servo_cfg.presets.count(preset)) fail("no servo preset '" + preset + "'");
      servo_cfg.preset = preset;
    }
    omni_gait::robot::RobotModel model;
    const std::string xml = loadRobot(urdf, robot, &model);
    // The start pose (as walk_probe and sim_node): `start`, with the sim config's start_positions
    // on top.
    std::map<std::string, double> pose = start;
    for (const auto& kv : sim_cfg.start_positions) pose[kv.first] = kv.second;
    sim_cfg.start_positions = pose;
    sim_ = omni_gait::sim::Simulator::create(xml, omni_gait::sim::jointRoles(model), sim_cfg, servo_cfg, &err,
                                            omni_gait::sim::fileFolder(urdf));
    if (!sim_) fail(err);
    for (int j = 0; j < sim_->numJoints(); ++j) names_.push_back(sim_->jointName(j));
  }

  /// Sets the targets (by joint name, or an array in joint_names order), then runs the physics for
  /// `duration` [s] (rounded to whole physics steps, at least one); returns the state.
  py::dict step(const py::object& targets, double duration) {
    if (!std::isfinite(duration) || duration < 0.0 || duration > 3600.0)
      fail("duration must be in [0, 3600] s, got " + std::to_string(duration));
    if (py::isinstance<py::dict>(targets)) {
      const auto m = targets.cast<std::map<std::string, double>>();
      std::vector<std::pair<int, double>> set;  // all names checked before any target is set
      for (const auto& kv : m) {
        const int j = sim_->jointIndex(kv.first);
        if (j < 0) fail("unknown joint '" + kv.first + "'");
        if (!std::isfinite(kv.second)) fail("target of joint '" + kv.first + "' is not finite");
        set.emplace_back(j, kv.second);
      }
      for (const auto& s : set) sim_->setTarget(s.first, s.second);
    } else if (!targets.is_none()) {
      const auto v = targets.cast<std::vector<double>>();
      if (static_cast<int>(v.size()) != sim_->numJoints())
        fail("targets must have one value per joint (" + std::to_string(sim_->numJoints()) + "), got " +
             std::to_string(v.size()));
      for (std::size_t j = 0; j < v.size(); ++j)
        if (!std::isfinite(v[j])) fail("target of joint '" + names_[j] + "' is not finite");
      for (std::size_t j = 0; j < v.size(); ++j) sim_->setTarget(static_cast<int>(j), v[j]);
    }
    const int n = std::max(1, static_cast<int>(std::lround(duration / sim_->dt())));
    for (int i = 0; i < n; ++i) sim_->step();
    return state();
  }

  py::dict state() {
    const omni_gait::sim::SimState& s = sim_->state();
    py::dict d;
    d["time"] = s.time;
    d["position"] = vec(s.position);
    d["velocity"] = vec(s.velocity);
    d["effort"] = vec(s.effort);
    d["base_position"] = vec(s.base.translation().data(), 3);
    const Eigen::Quaterniond q(s.base.linear());
    const double xyzw[4] = {q.x(), q.y(), q.z(), q.w()};
    d["base_orientation"] = vec(xyzw, 4);
    d["base_linear_velocity"] = vec(s.base_linear_velocity.data(), 3);
    d["base_angular_velocity"] = vec(s.base_angular_velocity.data(), 3);
    const Eigen::Quaterniond qi(s.imu_orientation);
    const double imu_xyzw[4] = {qi.x(), qi.y(), qi.z(), qi.w()};
    d["imu_orientation"] = vec(imu_xyzw, 4);  // relative to gravity (sim_node's imu)
    // The angular velocity in the base_link frame (sim_node's imu, walk_probe's --feedback sample).
    const Eigen::Vector3d w_body = s.base.linear().transpose() * s.base_angular_velocity;
    d["imu_angular_velocity"] = vec(w_body.data(), 3);
    d["imu_linear_acceleration"] = vec(s.imu_linear_acceleration.data(), 3);
    d["fallen"] = s.fallen;
    d["fall_reason"] = std::string(s.fall_reason);
    d["contacts"] = s.contacts;
    return d;
  }

  void push(const std::string& link, const std::vector<double>& impulse, double duration) {
    std::string err;
    if (!sim_->push(link, vector3(impulse, "impulse"), duration, &err)) fail(err);
  }

  void reset() { sim_->reset(); }
  double dt() const { return sim_->dt(); }
  const std::vector<std::string>& jointNames() const { return names_; }

 private:
  std::unique_ptr<omni_gait::sim::Simulator> sim_;
  std::vector<std::string> names_;
};

/// ProbeError (bad options or files), ProbeTimeout and ProbeInterrupted as walk_probe()'s Python errors.
template <class F>
auto probeErrors(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const omni_gait::probe::ProbeTimeout& e) {
    throw py::value_error(std::string("walk_probe: ") + e.what());
  } catch (const omni_gait::probe::ProbeError& e) {
    throw py::value_error(std::string("walk_probe: error: ") + e.what());
  } catch (const omni_gait::probe::ProbeInterrupted&) {
    throw py::error_already_set();
  }
}

/// The caller's Ctrl-C, polled by the run.
bool interrupted() {
  py::gil_scoped_acquire gil;
  return PyErr_CheckSignals() != 0;  // a pending KeyboardInterrupt stays set for the caller
}

/// walk_probe's run in this process (walk_probe_run.h) with the GIL released; a Ctrl-C stops it.
py::dict walkProbe(const std::vector<std::string>& args, bool trace, bool report, double timeout) {
  std::string out, trace_text, json_text;
  omni_gait::probe::TextSink out_sink(&out);
  omni_gait::probe::ProbeIo io;
  io.out = &out_sink;
  io.trace = trace ? &trace_text : nullptr;
  io.json = report ? &json_text : nullptr;
  io.timeout = timeout;
  io.interrupted = interrupted;
  const int status = probeErrors([&] {
    py::gil_scoped_release nogil;
    return omni_gait::probe::runWalkProbe(args, io);
  });
  py::dict d;
  d["status"] = status;
  d["stdout"] = out;
  d["trace"] = trace ? py::object(py::str(trace_text)) : py::object(py::none());
  d["json"] = report ? py::object(py::str(json_text)) : py::object(py::none());
  return d;
}

/// The run description's keys (walk_run's doc string).
const char* const kRunKeys[] = {
    "config", "config_text", "params", "urdf", "robot", "sim", "sim_text", "servo", "servo_text", "preset", "rate",
    "segments", "pushes", "obstacles", "restart_hold", "soft_start", "finish_stop", "start_in_place",
    "in_place_time", "feedback", "feedback_text", "reference", "save_reference", "feedback_from", "imu_dropouts",
    "check", "trace_path", "json_path"};

/// A value of the run description by key, cast to T (ValueError naming the key when it is not one).
template <class T>
T runValue(const py::handle& v, const std::string& key) {
  try {
    return v.cast<T>();
  } catch (const py::cast_error&) {
    fail("walk_run: " + key + ": wrong type (" + std::string(py::str(py::type::of(v).attr("__name__"))) + ")");
  }
}

std::array<double, 3> array3(const py::handle& v, const std::string& key) {
  const auto x = runValue<std::vector<double>>(v, key);
  if (x.size() != 3) fail("walk_run: " + key + " must have 3 components, got " + std::to_string(x.size()));
  return {{x[0], x[1], x[2]}};
}

/// One item of a list of maps: its keys among `allowed`.
py::dict runItem(const py::handle& v, const std::string& key, std::initializer_list<const char*> allowed) {
  const py::dict d = runValue<py::dict>(v, key);
  for (const auto& kv : d) {
    const std::string k = py::str(kv.first);
    bool ok = false;
    for (const char* a : allowed) ok = ok || k == a;
    if (!ok) fail("walk_run: " + key + ": unknown key '" + k + "'");
  }
  return d;
}

void runLists(const py::dict& d, omni_gait::probe::ProbeRun* run) {
  if (d.contains("segments"))
    for (const auto& s : runValue<py::list>(d["segments"], "segments")) {
      const py::dict g = runItem(s, "segments", {"velocity", "walk", "duration"});
      const bool walk = g.contains("walk") ? runValue<bool>(g["walk"], "segments.walk") : true;
      const std::array<double, 3> v =
          g.contains("velocity") ? array3(g["velocity"], "segments.velocity") : std::array<double, 3>{{0, 0, 0}};
      if (!g.contains("duration")) fail("walk_run: segments: a segment needs a duration");
      run->segments.push_back(omni_gait::probe::makeSegment(v, walk, runValue<double>(g["duration"], "segments.duration")));
    }
  if (d.contains("pushes"))
    for (const auto& p : runValue<py::list>(d["pushes"], "pushes")) {
      const py::dict g = runItem(p, "pushes", {"time", "link", "impulse", "duration"});
      if (!g.contains("time") || !g.contains("link") || !g.contains("impulse"))
        fail("walk_run: pushes: a push needs time, link and impulse");
      const double duration = g.contains("duration") ? runValue<double>(g["duration"], "pushes.duration")
                                                     : omni_gait::probe::PushSpec{}.duration;
      run->pushes.push_back(omni_gait::probe::makePush(runValue<double>(g["time"], "pushes.time"),
                                                      runValue<std::string>(g["link"], "pushes.link"),
                                                      array3(g["impulse"], "pushes.impulse"), duration));
    }
  if (d.contains("obstacles"))
    for (const auto& o : runValue<py::list>(d["obstacles"], "obstacles")) {
      const py::dict g = runItem(o, "obstacles", {"size", "pose"});
      if (!g.contains("size") || !g.contains("pose")) fail("walk_run: obstacles: an obstacle needs size and pose");
      std::vector<double> v = runValue<std::vector<double>>(g["size"], "obstacles.size");
      const std::vector<double> pose = runValue<std::vector<double>>(g["pose"], "obstacles.pose");
      if (v.size() != 3 || (pose.size() != 3 && pose.size() != 6))
        fail("walk_run: obstacles: size takes 3 values, pose 3 or 6");
      v.insert(v.end(), pose.begin(), pose.end());
      run->obstacles.push_back(omni_gait::probe::makeObstacle(v));
    }
  if (d.contains("imu_dropouts"))
    for (const auto& w : runValue<py::list>(d["imu_dropouts"], "imu_dropouts")) {
      const auto t = runValue<std::vector<double>>(w, "imu_dropouts");
      if (t.size() != 2 || !(t[1] > t[0])) fail("walk_run: imu_dropouts: each takes (t0, t1) with t1 > t0");
      run->imu_dropouts.emplace_back(t[0], t[1]);
    }
}

/// The run description (a dict, walk_run's doc string) as walk_probe's ProbeRun.
omni_gait::probe::ProbeRun probeRun(const py::dict& d) {
  for (const auto& kv : d) {
    const std::string k = py::str(kv.first);
    bool known = false;
    for (const char* key : kRunKeys) known = known || k == key;
    if (!known) fail("walk_run: unknown key '" + k + "'");
  }
  omni_gait::probe::ProbeRun run;
  auto text = [&](const char* k, std::string* out) {
    if (d.contains(k) && !d[k].is_none()) *out = runValue<std::string>(d[k], k);
  };
  auto number = [&](const char* k, double* out) {
    if (d.contains(k)) *out = runValue<double>(d[k], k);
  };
  auto flag = [&](const char* k, bool* out) {
    if (d.contains(k)) *out = runValue<bool>(d[k], k);
  };
  text("config", &run.config.path);
  text("config_text", &run.config.text);
  text("urdf", &run.urdf);
  text("robot", &run.robot);
  text("sim", &run.sim.path);
  text("sim_text", &run.sim.text);
  text("servo", &run.servo.path);
  text("servo_text", &run.servo.text);
  text("preset", &run.preset);
  text("feedback", &run.feedback.path);
  text("feedback_text", &run.feedback.text);
  text("reference", &run.reference);
  text("save_reference", &run.save_reference);
  text("trace_path", &run.trace_path);
  text("json_path", &run.json_path);
  number("rate", &run.rate);
  number("restart_hold", &run.restart_hold);
  number("in_place_time", &run.in_place_time);
  number("feedback_from", &run.feedback_from);
  flag("soft_start", &run.soft_start);
  flag("finish_stop", &run.finish_stop);
  flag("start_in_place", &run.start_in_place);
  flag("check", &run.check);
  if (d.contains("params"))
    for (const auto& kv : runValue<py::dict>(d["params"], "params"))
      run.params.emplace_back(runValue<std::string>(kv.first, "params"), runValue<double>(kv.second, "params"));
  runLists(d, &run);
  return run;
}

/// The report as Python values: maps as dicts, lists, numbers as json.loads gives --json's.
py::object reportObject(const omni_gait::probe::ReportValue& v) {
  using Kind = omni_gait::probe::ReportValue::Kind;
  switch (v.kind) {
    case Kind::kNull: return py::none();
    case Kind::kBool: return py::bool_(v.boolean);
    case Kind::kNumber:
      if (v.integral()) return py::int_(std::stoll(v.text));
      return py::float_(v.value());
    case Kind::kString: return py::str(v.text);
    case Kind::kList: {
      py::list l;
      for (const auto& item : v.items) l.append(reportObject(item));
      return std::move(l);
    }
    case Kind::kMap: {
      py::dict d;
      for (const auto& kv : v.fields) d[py::str(kv.first)] = reportObject(kv.second);
      return std::move(d);
    }
  }
  return py::none();
}

/// walk_probe's run of a run description (a dict) in this process, with the GIL released.
py::dict walkRun(const py::dict& description, bool trace, bool report, bool csv, bool json, double timeout) {
  const omni_gait::probe::ProbeRun run = probeErrors([&] { return probeRun(description); });
  std::string out, csv_text;
  omni_gait::probe::TextSink out_sink(&out);
  omni_gait::probe::ProbeIo io;
  io.out = &out_sink;
  io.trace = csv ? &csv_text : nullptr;
  io.columns = trace;
  io.timeout = timeout;
  io.interrupted = interrupted;
  const omni_gait::probe::ProbeResult result = probeErrors([&] {
    py::gil_scoped_release nogil;
    return omni_gait::probe::runProbe(run, io);
  });
  py::dict d;
  d["status"] = result.status;
  d["stdout"] = out;
  py::object columns = py::none(), values = py::none(), json_text = py::none();
  if (trace && !result.checked) {
    py::dict c;
    for (std::size_t i = 0; i < result.trace.names.size(); ++i)
      c[py::str(result.trace.names[i])] = vec(result.trace.values[i]);
    columns = c;
  }
  if ((report || json) && !result.checked) {
    const omni_gait::probe::ReportValue tree = omni_gait::probe::probeReport(run, result);
    if (report) values = reportObject(tree);
    if (json) json_text = py::str(tree.json());
  }
  d["trace"] = columns;
  d["report"] = values;
  d["csv"] = csv && !result.checked ? py::object(py::str(csv_text)) : py::object(py::none());
  d["json"] = json_text;
  return d;
}

/// GaitEngine and GaitController: the controller's two faces.
void defineEngine(py::module_& m) {
  py::class_<PyGaitEngine>(m, "GaitEngine", R"doc(
The gait engine (Missura and Behnke 2013) with a configuration.

GaitEngine(config=None, urdf=None, robot=None, params={}, pure=False)
  config: gait YAML (config/*.yaml; None: Table I); params: {name: value} on top (C1-C27, Ct0,
  Ct1, nominal_period, Cs0-Cs2, arm_*); urdf (+ robot.yaml): the robot layer's leg geometry,
  joint limits, signs and offsets, and step() adds "targets" in joint_names order; pure: the
  paper's equations only.)doc")
      .def(py::init<const std::string&, const std::string&, const std::string&, const std::map<std::string, double>&,
                    bool>(),
           py::arg("config") = "", py::arg("urdf") = "", py::arg("robot") = "",
           py::arg("params") = std::map<std::string, double>{}, py::arg("pure") = false)
      .def("step", &PyGaitEngine::engineStep, py::arg("dt"), py::arg("velocity"), py::arg("walk") = true,
           "One tick of dt [s] at normalized gait velocity V~ (vx, vy, vphi): dict with tau [rad], V, blend, "
           "state, support, legs (2x6: hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll) and arms "
           "(2x3) [rad] (row 0 right), leg_params (2x6: eta, leg_roll, leg_pitch, leg_yaw, foot_roll, "
           "foot_pitch), and with a URDF the URDF joint targets [rad]")
      .def("set_params", &PyGaitEngine::setParams, py::arg("params"),
           "Validates {name: value} and slews it in (ValueError naming the parameter; nothing applied)")
      .def_property_readonly("config", &PyGaitEngine::config, "The parameters in force {name: value}")
      .def_property_readonly("joint_names", &PyGaitEngine::jointNames, "URDF joint names of step()'s targets")
      .def_property_readonly("time_scale", &PyGaitEngine::timeScale,
                             "How much slower than configured the pattern is played (joint speed limits) [1]")
      .def("reset", &PyGaitEngine::reset, "Back to halted");

  py::class_<PyGaitController>(m, "GaitController", R"doc(
gait_node's control tick without ROS (src/controller/gait_controller.h, the C++ of gait_node and
walk_probe): the command mapping (cmd_vel / max_velocity -> V~), the balance feedback on an optional
IMU sample, the engine, the robot layer's targets, the open-loop odometry.

GaitController(config=None, urdf=None, robot=None, params={}, pure=False, feedback=None,
               reference=None, max_velocity=None)
  config, urdf, robot, params, pure: as GaitEngine; feedback: a feedback YAML (config/feedback*.yaml,
  its `feedback:` map; None: off); reference: a saved feedback reference (walk_probe
  --save-reference); max_velocity: (x, y, phi) [m/s, m/s, rad/s], the speeds of V~ = 1 (None: the
  robot description's, else the default; gait_node takes ~max_velocity).)doc")
      .def(py::init<const std::string&, const std::string&, const std::string&, const std::map<std::string, double>&,
                    bool, const std::string&, const std::string&, const std::vector<double>&>(),
           py::arg("config") = "", py::arg("urdf") = "", py::arg("robot") = "",
           py::arg("params") = std::map<std::string, double>{}, py::arg("pure") = false, py::arg("feedback") = "",
           py::arg("reference") = "", py::arg("max_velocity") = std::vector<double>{})
      .def("step", &PyGaitController::controllerStep, py::arg("dt"), py::arg("command"), py::arg("walk") = false,
           py::arg("imu") = py::none(), py::arg("si") = true, py::arg("walk_on_command") = true,
           py::arg("feedback") = true,
           "One tick of dt [s]: command (cmd_vel's linear.x, linear.y, angular.z [m/s, m/s, rad/s]; with si=False "
           "V~ itself); walk: walk at a zero command too (~walk_in_place); walk_on_command: a non-zero command "
           "walks (False: walk alone decides); imu: the sample of this tick, {'orientation': (x, y, z, w) "
           "relative to gravity, 'angular_velocity': (3) body frame [rad/s], optional} or None; feedback: step "
           "the balance feedback (False: no correction, the feedback left as it is). Returns GaitEngine.step's "
           "dict and command (V~ given to the engine), walk (its walk flag), correction (the feedback's, by name, "
           "and active), feedback (status, gate, fade, readiness, fused_pitch, fused_roll, rate, reference, "
           "confidence, deviation, learning, dropouts, rejected_samples, correction), odometry (x, y [m], yaw "
           "[rad], velocity [m/s, m/s, rad/s])")
      .def("set_params", &PyGaitController::setParams, py::arg("params"),
           "Validates {name: value} and slews it in (ValueError naming the parameter; nothing applied)")
      .def_property_readonly("config", &PyGaitController::config, "The parameters in force {name: value}")
      .def_property_readonly("joint_names", &PyGaitController::jointNames, "URDF joint names of step()'s targets")
      .def_property("max_velocity", &PyGaitController::maxVelocityList, &PyGaitController::setMaxVelocity,
                    "The speeds of V~ = 1 (x, y, phi) [m/s, m/s, rad/s]: the command mapping's and the odometry's")
      .def("reset_odometry", &PyGaitController::resetOdometry, "The odometry back to the origin");
}

/// Simulator: the simulator core.
void defineSimulator(py::module_& m) {
  py::class_<PySimulator>(m, "Simulator", R"doc(
The ODE simulator with compliant servos (the core of sim_node, no ROS).

Simulator(urdf, sim=None, servo=None, robot=None, start={}, preset=None)
  sim, servo: config/sim.yaml, config/servo.yaml (None: built-in defaults); robot: robot.yaml;
  start: start pose {URDF joint: angle} (the sim config's start_positions on top); preset: a
  servo preset of the servo config (e.g. "stiff").)doc")
      .def(py::init<const std::string&, const std::string&, const std::string&, const std::string&,
                    const std::map<std::string, double>&, const std::string&>(),
           py::arg("urdf"), py::arg("sim") = "", py::arg("servo") = "", py::arg("robot") = "",
           py::arg("start") = std::map<std::string, double>{}, py::arg("preset") = "")
      .def("step", &PySimulator::step, py::arg("targets") = py::none(), py::arg("duration") = 0.0,
           "Sets targets ({joint: angle} or one per joint_names) [rad], runs the physics for duration [s] "
           "(at least one step), returns the state: time, position, velocity, effort (per joint), "
           "base_position [m], base_orientation (x, y, z, w), base_linear_velocity, base_angular_velocity "
           "(world), imu_orientation (x, y, z, w; relative to gravity: a tilted floor's tilt included), "
           "imu_angular_velocity, imu_linear_acceleration (base_link frame), fallen, fall_reason, contacts")
      .def("state", &PySimulator::state, "The state after the last step (see step)")
      .def("push", &PySimulator::push, py::arg("link"), py::arg("impulse"), py::arg("duration") = 0.0,
           "Applies impulse [N s] (world) at link's centre of mass over duration [s]")
      .def("reset", &PySimulator::reset, "The robot back in its start pose")
      .def_property_readonly("dt", &PySimulator::dt, "Physics step [s]")
      .def_property_readonly("joint_names", &PySimulator::jointNames, "Joint names in the simulator's order");
}

/// The command mapping and walk_probe's run (walk_run, walk_probe).
void defineFunctions(py::module_& m) {
  m.def("normalize_command",
        [](const std::vector<double>& command, const std::vector<double>& max_velocity) {
          return list3(omni_gait::controller::normalizeCommand(command3(command), maxVelocity(max_velocity)));
        },
        py::arg("command"), py::arg("max_velocity"), R"doc(
The command mapping of gait_node, eq. (20): cmd_vel (linear.x, linear.y, angular.z) [m/s, m/s,
rad/s] divided by max_velocity (x, y, phi) per axis: the normalized gait velocity target V~ [1]
that the engine gets (it bounds V~ itself, see bounded_command). ValueError on a non-finite
command or a max_velocity not positive.)doc");
  m.def("bounded_command",
        [](const std::vector<double>& command, const std::vector<double>& max_velocity, double p) {
          if (!(p > 0.0) || !std::isfinite(p)) fail("p must be positive and finite");
          return list3(omni_gait::controller::boundedCommand(command3(command), maxVelocity(max_velocity), p));
        },
        py::arg("command"), py::arg("max_velocity"), py::arg("p") = omni_gait::GaitConfig{}.C21, R"doc(
Eq. (20) whole: V~ of normalize_command divided by its p-norm ||V~||_p when that exceeds 1 (p =
C21, Table I's 3.5 by default): the bounded target V^ the engine slews towards.)doc");

  m.def("walk_run", &walkRun, py::arg("run"), py::arg("trace") = true, py::arg("report") = true,
        py::arg("csv") = false, py::arg("json") = false, py::arg("timeout") = 0.0, R"doc(
walk_probe's run of a run description in this process (src/tools/walk_probe_run.h's ProbeRun; what
walk_probe's options describe, as data). `run` is a dict; every key is optional:
  config, sim, servo, feedback: file paths, or config_text, sim_text, servo_text, feedback_text:
    YAML text parsed by the same loaders as the files (the path key, if given, names the text in
    error lines); params {name: value} (--param); urdf, robot (paths); preset; rate [Hz];
  segments [{"velocity": (vx, vy, vphi) V~, "walk": True, "duration": s}] (walk False: a stop);
  pushes [{"time": s, "link": name, "impulse": (3) N s, "duration": s (0.05)}];
  obstacles [{"size": (3) m, "pose": (3) or (6): x y z [m] roll pitch yaw [rad]}];
  restart_hold, soft_start, finish_stop, start_in_place, in_place_time; reference, save_reference
  (paths), feedback_from [s], imu_dropouts [(t0, t1)]; check; trace_path, json_path (files too).
Returns {"status": 0 (did not fall) or 1 (fell), "stdout": walk_probe's report lines, "trace":
{column: numpy array} (trace=True; the --trace columns, one row per control tick, the CSV's
numbers), "report": the --json report's values (report=True; dicts, lists, numbers as json.loads
gives them), "csv": the --trace CSV text (csv=True), "json": the --json text (json=True)}; with
check True only status and stdout. ValueError with walk_probe's line on a bad description or
file ("walk_probe: error: ...") and after `timeout` [s] of wall time (0: none); a Ctrl-C raises
KeyboardInterrupt. The GIL is released while it runs.)doc");

  m.def("walk_probe", &walkProbe, py::arg("args"), py::arg("trace") = false, py::arg("report") = false,
        py::arg("timeout") = 0.0, R"doc(
walk_probe's run in this process (the command line's arguments `args`, without the program name;
src/tools/walk_probe_run.h). Returns {"status": 0 (did not fall) or 1 (fell), "stdout": its report
lines, "trace": the --trace CSV text (trace=True, else None), "json": the --json report's text
(report=True, else None)}; trace and report replace --trace and --json files. ValueError with
walk_probe's one line on bad options or files ("walk_probe: error: ...") and after `timeout` [s]
of wall time (0: none); a Ctrl-C raises KeyboardInterrupt. The GIL is released while it runs.)doc");
}

}  // namespace

PYBIND11_MODULE(_omni_gait, m) {
  m.doc() = "omni_gait: the gait engine, robot layer and simulator (C++), without ROS";
  defineEngine(m);
  defineSimulator(m);
  defineFunctions(m);
}
