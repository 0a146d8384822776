// Validation of GaitConfig and ArmConfig: every value finite and inside its documented range.
//
// Not real-time safe (builds a message string); call it before the control loop, never in a tick.
// An invalid set is refused as a whole: the engine keeps its last valid configuration.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "omni_gait/config.h"

namespace omni_gait {

/// Outcome of a validation: empty `parameter` means valid.
struct ConfigError {
  std::string parameter;  ///< offending parameter, e.g. "C6"; empty when the set is valid
  std::string message;    ///< one line naming the parameter, its value and the allowed range
  bool ok() const { return parameter.empty(); }
};

namespace detail {

inline std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

inline std::string formatRange(const ParamRange& r) {
  return std::string(r.lo_open ? "(" : "[") + formatNumber(r.lo) + ", " + formatNumber(r.hi) +
         (r.hi_open ? ")" : "]");
}

inline bool inRange(double v, const ParamRange& r) {
  const bool lo_ok = r.lo_open ? v > r.lo : v >= r.lo;
  const bool hi_ok = r.hi_open ? v < r.hi : v <= r.hi;
  return lo_ok && hi_ok;
}

inline ConfigError fail(const std::string& name, const std::string& what) {
  return {name, "invalid gait parameter " + name + ": " + what};
}

}  // namespace detail

/// Checks one value against the fixed range of parameter `p` (finite and in range).
inline ConfigError validateValue(const ParamInfo& p, double value) {
  if (!std::isfinite(value)) return detail::fail(p.name, detail::formatNumber(value) + " is not finite");
  if (!detail::inRange(value, p.range)) {
    return detail::fail(p.name, detail::formatNumber(value) + " is out of range, allowed " +
                                    detail::formatRange(p.range));
  }
  return {};
}

/// Validates a whole GaitConfig: each value in its range, then the relations
/// C6 <= C1 (the push must not overstretch the leg, Sec. III-B2), C1 + C8 + C9 <= 1 (eta stays
/// in [0, 1], Sec. III-A), 0 <= Ct0 < Ct1 < pi (eqs. (11), (15)-(16), docs/equations.md, "Motion
/// Pattern"), and a phase step (24) that is positive and at most pi/2 per T0 at every gait velocity
/// in [-1, 1]^3.
inline ConfigError validate(const GaitConfig& c) {
  for (const ParamInfo& p : gaitParams()) {
    ConfigError e = validateValue(p, c.*(p.member));
    if (!e.ok()) return e;
  }
  using detail::fail;
  using detail::formatNumber;
  if (c.C6 > c.C1) {
    return fail("C6", formatNumber(c.C6) + " exceeds C1 = " + formatNumber(c.C1) +
                          ", allowed [0, C1] (the push would overstretch the leg)");
  }
  if (c.C1 + c.C8 + c.C9 > 1.0) {
    return fail("C8", "C1 + C8 + C9 = " + formatNumber(c.C1 + c.C8 + c.C9) +
                          " exceeds 1, allowed C8 in [0, 1 - C1 - C9 = " +
                          formatNumber(1.0 - c.C1 - c.C9) + "]");
  }
  if (!(c.Ct0 < c.Ct1)) {
    return fail("Ct1", formatNumber(c.Ct1) + " is not above Ct0 = " + formatNumber(c.Ct0) +
                           ", allowed (Ct0, pi)");
  }
  const double slowest = c.C25 + std::fmin(0.0, c.C26) + std::fmin(0.0, c.C27);
  if (!(slowest > 0.0)) {
    return fail("C26", "C25 + min(0, C26) + min(0, C27) = " + formatNumber(slowest) +
                           " must be above 0 (the motion phase must advance at every gait velocity)");
  }
  const double fastest = c.C25 + std::fmax(0.0, c.C26) + std::fmax(0.0, c.C27);
  if (fastest > M_PI / 2) {
    return fail("C26", "C25 + max(0, C26) + max(0, C27) = " + formatNumber(fastest) +
                           " exceeds pi/2 per T0, the largest phase step allowed");
  }
  return {};
}

/// Validates an ArmConfig: finite values in range.
inline ConfigError validate(const ArmConfig& a) {
  for (const ArmParamInfo& p : armParams()) {
    const double v = a.*(p.member);
    const ParamRange& r = p.range;
    if (!std::isfinite(v) || !detail::inRange(v, r)) {
      return {p.name, std::string("invalid arm parameter ") + p.name + ": " +
                          detail::formatNumber(v) + " is out of range, allowed " +
                          detail::formatRange(r)};
    }
  }
  return {};
}

}  // namespace omni_gait
