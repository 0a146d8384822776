// walk_probe's report (walk_probe_run.h): the values of a run's --json report as a ReportValue tree,
// written as --json's text or handed to the Python binding as a dict.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "walk_probe_run.h"

namespace omni_gait {
namespace probe {

ReportValue ReportValue::of(bool b) {
  ReportValue v;
  v.kind = Kind::kBool;
  v.boolean = b;
  return v;
}

ReportValue ReportValue::number(double x) {
  if (!std::isfinite(x)) return null();
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  ReportValue v;
  v.kind = Kind::kNumber;
  v.text = buf;
  return v;
}

ReportValue ReportValue::integer(long long x) {
  ReportValue v;
  v.kind = Kind::kNumber;
  v.text = std::to_string(x);
  return v;
}

ReportValue ReportValue::string(const std::string& s) {
  ReportValue v;
  v.kind = Kind::kString;
  v.text = s;
  return v;
}

ReportValue ReportValue::list(bool multiline) {
  ReportValue v;
  v.kind = Kind::kList;
  v.multiline = multiline;
  return v;
}

ReportValue ReportValue::map() {
  ReportValue v;
  v.kind = Kind::kMap;
  return v;
}

ReportValue& ReportValue::add(const std::string& key, ReportValue v) {
  fields.emplace_back(key, std::move(v));
  return *this;
}

ReportValue& ReportValue::push(ReportValue v) {
  items.push_back(std::move(v));
  return *this;
}

bool ReportValue::integral() const {
  return kind == Kind::kNumber && text.find_first_of(".eEn") == std::string::npos;
}

double ReportValue::value() const { return std::strtod(text.c_str(), nullptr); }

namespace {

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

/// A value on one line (a multi-line list of the top level: one item per line, indented).
std::string inlineJson(const ReportValue& v) {
  using Kind = ReportValue::Kind;
  switch (v.kind) {
    case Kind::kNull: return "null";
    case Kind::kBool: return v.boolean ? "true" : "false";
    case Kind::kNumber: return v.text;
    case Kind::kString: return quoted(v.text);
    case Kind::kList: {
      std::string o = v.multiline ? "[\n" : "[";
      for (std::size_t i = 0; i < v.items.size(); ++i) {
        if (v.multiline) o += "    " + inlineJson(v.items[i]) + (i + 1 < v.items.size() ? "," : "") + "\n";
        else o += (i ? ", " : "") + inlineJson(v.items[i]);
      }
      return o + (v.multiline ? "  ]" : "]");
    }
    case Kind::kMap: {
      std::string o = "{";
      for (std::size_t i = 0; i < v.fields.size(); ++i)
        o += (i ? ", " : "") + quoted(v.fields[i].first) + ": " + inlineJson(v.fields[i].second);
      return o + "}";
    }
  }
  return "null";
}

ReportValue numbers(const double* v, int n) {
  ReportValue l = ReportValue::list();
  for (int i = 0; i < n; ++i) l.push(ReportValue::number(v[i]));
  return l;
}

ReportValue feedbackReport(const ProbeRun& run, const FeedbackSummary& fs) {
  ReportValue f = ReportValue::map();
  f.add("file", ReportValue::string(run.feedback.path)).add("enabled", ReportValue::of(fs.enabled));
  f.add("status", ReportValue::integer(fs.status)).add("confidence", ReportValue::number(fs.confidence));
  f.add("active_time", ReportValue::number(fs.active_time));
  f.add("dropouts", ReportValue::integer(static_cast<long long>(fs.dropouts)));
  f.add("rejected_samples", ReportValue::integer(static_cast<long long>(fs.rejected_samples)));
  f.add("max_deviation", numbers(fs.max_deviation, 2));
  return f;
}

ReportValue segmentsReport(const ProbeResult& result) {
  ReportValue l = ReportValue::list(true);
  for (std::size_t i = 0; i < result.segments.size(); ++i) {
    const SegmentResult& r = result.segments[i];
    ReportValue s = ReportValue::map();
    s.add("index", ReportValue::integer(static_cast<long long>(i))).add("command", numbers(r.seg.v.data(), 3));
    s.add("walk", ReportValue::of(r.seg.walk)).add("start", ReportValue::number(r.start));
    s.add("duration", ReportValue::number(r.duration)).add("vx", ReportValue::number(r.vx));
    s.add("vy", ReportValue::number(r.vy)).add("wz", ReportValue::number(r.wz)).add("fell", ReportValue::of(r.fell));
    l.push(s);
  }
  return l;
}

ReportValue pushesReport(const ProbeResult& result) {
  ReportValue l = ReportValue::list(true);
  for (const PushResult& p : result.pushes) {
    ReportValue m = ReportValue::map();
    m.add("time", ReportValue::number(p.spec.time)).add("link", ReportValue::string(p.spec.link));
    m.add("impulse", numbers(p.spec.impulse.data(), 3)).add("duration", ReportValue::number(p.spec.duration));
    m.add("applied", ReportValue::of(p.applied));
    m.add("applied_at", p.applied ? ReportValue::number(p.applied_at) : ReportValue::null());
    m.add("tau", p.applied ? ReportValue::number(p.tau) : ReportValue::null());
    l.push(m);
  }
  return l;
}

ReportValue obstaclesReport(const ProbeRun& run) {
  ReportValue l = ReportValue::list();
  for (const ObstacleSpec& o : run.obstacles) {
    ReportValue m = ReportValue::map();
    m.add("size", numbers(o.size.data(), 3)).add("position", numbers(o.pose.data(), 3));
    l.push(m);
  }
  return l;
}

/// Tracking error of the leg joints [rad] by URDF joint name (as run_scenario's ROS backend names them).
ReportValue trackingReport(const std::vector<JointError>& errors) {
  ReportValue m = ReportValue::map();
  for (const JointError& e : errors) {
    ReportValue j = ReportValue::map();
    j.add("rms", ReportValue::number(e.rms)).add("max", ReportValue::number(e.max));
    m.add(e.joint, j);
  }
  return m;
}

}  // namespace

std::string ReportValue::json() const {
  if (kind != Kind::kMap) return inlineJson(*this) + "\n";
  std::string o = "{\n";
  for (std::size_t i = 0; i < fields.size(); ++i)
    o += "  " + quoted(fields[i].first) + ": " + inlineJson(fields[i].second) + (i + 1 < fields.size() ? "," : "") + "\n";
  return o + "}\n";
}

ReportValue probeReport(const ProbeRun& run, const ProbeResult& r) {
  using V = ReportValue;
  V j = V::map();
  j.add("config", V::string(run.config.path)).add("servo_preset", V::string(run.preset));
  V params = V::map();
  for (const auto& p : run.params) params.add(p.first, V::number(p.second));
  j.add("params", params).add("rate", V::number(run.rate)).add("restart_hold", V::number(run.restart_hold));
  j.add("soft_start", V::of(run.soft_start)).add("finish_stop", V::of(run.finish_stop));
  j.add("start_in_place", V::of(run.start_in_place));
  if (r.closed_loop) j.add("feedback", feedbackReport(run, r.feedback));
  j.add("fell", V::of(r.fell)).add("fall_time", r.fell ? V::number(r.fall_time) : V::null());
  j.add("fall_reason", r.fell ? V::string(r.fall_reason) : V::null());
  j.add("sim_time", V::number(r.sim_time)).add("wall_time", V::number(r.wall_time));
  V pose = V::map();
  pose.add("x", V::number(r.final_pose[0])).add("y", V::number(r.final_pose[1]));
  pose.add("z", V::number(r.final_pose[2])).add("yaw", V::number(r.final_pose[3]));
  j.add("final_pose", pose).add("max_tilt", V::number(r.max_tilt)).add("time_scale", V::number(r.time_scale));
  j.add("heating_per_m", r.distance > 0.05 ? V::number(r.heat / r.distance) : V::null());
  j.add("distance", V::number(r.distance));
  V shock = V::map();
  shock.add("touch_downs", V::integer(static_cast<long long>(r.touch_downs)));
  shock.add("mean", V::number(r.shock_mean)).add("max", V::number(r.shock_max));
  j.add("gear_shock", shock).add("segments", segmentsReport(r)).add("pushes", pushesReport(r));
  j.add("obstacles", obstaclesReport(run));
  j.add("tracking_error", trackingReport(r.tracking_error));
  j.add("tracking_error_walking", trackingReport(r.tracking_error_walking));
  return j;
}

}  // namespace probe
}  // namespace omni_gait
