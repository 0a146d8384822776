// walk_probe: an open-loop walking experiment in-process, without ROS: the gait engine drives the
// simulator core's servo targets at the control rate, nothing flows back from the simulator to
// the gait. Deterministic and as fast as the physics allows; for finding and tuning parameters.
//
//   walk_probe --config GAIT.yaml [--segment vx,vy,vphi,seconds]... [--urdf F] [--sim F]
//              [--servo F] [--preset NAME] [--rate HZ] [--trace FILE.csv]
//
// Segments give the normalized gait velocity target V~ (eq. (20)); "0,0,0,T" steps in place and
// "stop,T" stops. Prints one line per segment (achieved mean velocity) and a summary.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "omni_gait/engine.h"
#include "sim_config.h"
#include "simulator.h"
#include "yaml_config.h"

namespace {

struct Segment {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  bool walk = true;
  double duration = 0.0;
};

[[noreturn]] void fail(const std::string& m) {
  std::fprintf(stderr, "walk_probe: error: %s\n", m.c_str());
  std::exit(2);
}

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  if (!f) fail("cannot read '" + path + "'");
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

Segment parseSegment(const std::string& s) {
  Segment seg;
  std::vector<double> v;
  std::stringstream ss(s);
  std::string part;
  bool stop = false;
  while (std::getline(ss, part, ',')) {
    if (part == "stop") {
      stop = true;
      continue;
    }
    char* end = nullptr;
    const double x = std::strtod(part.c_str(), &end);
    if (end == part.c_str() || *end || !std::isfinite(x)) fail("bad number '" + part + "' in --segment " + s);
    v.push_back(x);
  }
  if (stop && v.size() == 1) {
    seg.walk = false;
    seg.duration = v[0];
  } else if (!stop && v.size() == 4) {
    seg.v = Eigen::Vector3d(v[0], v[1], v[2]);
    seg.duration = v[3];
  } else {
    fail("--segment takes vx,vy,vphi,seconds or stop,seconds, got '" + s + "'");
  }
  if (!(seg.duration > 0)) fail("segment duration must be positive");
  return seg;
}

double yawOf(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.rotation();
  return std::atan2(R(1, 0), R(0, 0));
}

double tiltOf(const Eigen::Isometry3d& T) {
  const double c = std::clamp(T.rotation()(2, 2), -1.0, 1.0);
  return std::acos(c);
}

}  // namespace

int main(int argc, char** argv) {
  std::string src = OMNI_GAIT_SOURCE_DIR;
  std::string config_path, urdf_path = src + "/urdf/omni_gait.urdf", sim_path = src + "/config/sim.yaml",
                           servo_path = src + "/config/servo.yaml", preset, trace_path;
  double rate = 100.0;
  std::vector<Segment> segments;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto val = [&]() -> std::string {
      if (i + 1 >= argc) fail(a + " needs a value");
      return argv[++i];
    };
    if (a == "--config") config_path = val();
    else if (a == "--segment") segments.push_back(parseSegment(val()));
    else if (a == "--urdf") urdf_path = val();
    else if (a == "--sim") sim_path = val();
    else if (a == "--servo") servo_path = val();
    else if (a == "--preset") preset = val();
    else if (a == "--rate") rate = std::atof(val().c_str());
    else if (a == "--trace") trace_path = val();
    else fail("unknown option '" + a + "'");
  }
  if (segments.empty()) segments.push_back(parseSegment("1,0,0,10"));
  if (!(rate > 0 && rate <= 1000)) fail("--rate must be in (0, 1000] Hz");

  omni_gait::GaitConfig gait;
  omni_gait::ArmConfig arms;
  std::string err;
  if (!config_path.empty() && !omni_gait::loadConfigYaml(config_path, &gait, &arms, &err)) fail(err);
  omni_gait_sim::SimConfig sim_cfg;
  omni_gait_sim::ServoConfig servo_cfg;
  if (!omni_gait_sim::loadSimConfig(sim_path, &sim_cfg, &err)) fail(err);
  if (!omni_gait_sim::loadServoConfig(servo_path, &servo_cfg, &err)) fail(err);
  if (!preset.empty()) servo_cfg.preset = preset;

  // Start standing in the gait's halt pose.
  omni_gait::EngineOptions opt;
  opt.arms = arms;
  omni_gait::GaitEngine engine(gait, opt);
  omni_gait::GaitOutput out = engine.step(1.0 / rate, omni_gait::GaitInput{});
  const char* sides[2] = {"right_", "left_"};
  for (int s = 0; s < 2; ++s) {
    for (int j = 0; j < omni_gait::LegJoints::kSize; ++j)
      sim_cfg.start_positions[std::string(sides[s]) + omni_gait::kLegJointNames[j]] = out.legs[s][j];
    for (int j = 0; j < omni_gait::ArmJoints::kSize; ++j)
      sim_cfg.start_positions[std::string(sides[s]) + omni_gait::kArmJointNames[j]] = out.arms[s][j];
  }
  auto sim = omni_gait_sim::Simulator::create(readFile(urdf_path), sim_cfg, servo_cfg, &err);
  if (!sim) fail(err);
  int leg_idx[2][6], arm_idx[2][3];
  for (int s = 0; s < 2; ++s) {
    for (int j = 0; j < 6; ++j) leg_idx[s][j] = sim->jointIndex(std::string(sides[s]) + omni_gait::kLegJointNames[j]);
    for (int j = 0; j < 3; ++j) arm_idx[s][j] = sim->jointIndex(std::string(sides[s]) + omni_gait::kArmJointNames[j]);
  }
  const int steps_per_tick = std::max(1, static_cast<int>(std::lround(1.0 / rate / sim->dt())));
  const double tick = steps_per_tick * sim->dt();

  std::FILE* trace = trace_path.empty() ? nullptr : std::fopen(trace_path.c_str(), "w");
  if (trace) std::fprintf(trace, "t,x,y,z,yaw,tilt,tau,Vx,Vy,Vphi,r_hip_pitch_cmd,r_hip_pitch,r_knee_cmd,r_knee\n");
  double t = 0, max_tilt = 0, fall_time = -1;
  bool fell = false;
  for (std::size_t k = 0; k < segments.size() && !fell; ++k) {
    const Segment& seg = segments[k];
    const double t0 = t;
    // Displacement in the robot's own heading frame and unwrapped yaw, accumulated per tick.
    Eigen::Vector2d body_disp = Eigen::Vector2d::Zero();
    double yaw_total = 0;
    Eigen::Isometry3d prev = sim->state().base;
    omni_gait::GaitInput in;
    in.velocity = seg.v;
    in.walk = seg.walk;
    const int ticks = static_cast<int>(std::lround(seg.duration / tick));
    for (int n = 0; n < ticks; ++n) {
      out = engine.step(tick, in);
      for (int s = 0; s < 2; ++s) {
        for (int j = 0; j < 6; ++j) if (leg_idx[s][j] >= 0) sim->setTarget(leg_idx[s][j], out.legs[s][j]);
        for (int j = 0; j < 3; ++j) if (arm_idx[s][j] >= 0) sim->setTarget(arm_idx[s][j], out.arms[s][j]);
      }
      for (int i = 0; i < steps_per_tick; ++i) sim->step();
      t += tick;
      const omni_gait_sim::SimState& st = sim->state();
      max_tilt = std::max(max_tilt, tiltOf(st.base));
      const double yaw_prev = yawOf(prev);
      double dyaw = yawOf(st.base) - yaw_prev;
      yaw_total += std::atan2(std::sin(dyaw), std::cos(dyaw));
      const Eigen::Vector3d dp = st.base.translation() - prev.translation();
      body_disp += Eigen::Rotation2Dd(-yaw_prev) * Eigen::Vector2d(dp.x(), dp.y());
      prev = st.base;
      if (trace) {
        const Eigen::Vector3d p = st.base.translation();
        std::fprintf(trace, "%.3f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f,%.5f\n", t, p.x(), p.y(), p.z(),
                     yawOf(st.base), tiltOf(st.base), out.tau, out.V.x(), out.V.y(), out.V.z(), out.legs[0].hip_pitch,
                     st.position[leg_idx[0][2]], out.legs[0].knee, st.position[leg_idx[0][3]]);
      }
      if (st.fallen) {
        fell = true;
        fall_time = t;
        break;
      }
    }
    const double dur = t - t0;
    std::printf("segment %zu  cmd (%.2f, %.2f, %.2f)%s  %.1f s  mean v_x %.3f m/s  v_y %.3f m/s  w_z %.3f rad/s%s\n", k,
                seg.v.x(), seg.v.y(), seg.v.z(), seg.walk ? "" : " stop", dur, body_disp.x() / dur,
                body_disp.y() / dur, yaw_total / dur, fell ? "  FELL" : "");
  }
  const Eigen::Isometry3d fin = sim->state().base;
  std::printf("summary: fell %s  fall_time %.2f  sim_time %.2f  final x %.3f y %.3f yaw %.3f  max_tilt %.3f rad\n",
              fell ? "yes" : "no", fall_time, t, fin.translation().x(), fin.translation().y(), yawOf(fin), max_tilt);
  if (trace) std::fclose(trace);
  return 0;
}
