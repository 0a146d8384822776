// How a parameter's validated range is written, in docs/tuning.md's parameter tables
// (`gait_pattern --param-table`) and in gait_node's error lines: "[0, pi]", "(0, 100]", "[1, inf)".
// No ROS, not real-time safe.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "omni_gait/config.h"

namespace omni_gait {

/// A bound: multiples of pi/2 as "pi/2", "pi", "3 pi/2", "2 pi" (signed), others %g ("inf" too).
inline std::string formatBound(double v) {
  const double k = v / (M_PI / 2);
  char buf[32];
  if (v != 0.0 && std::fabs(k - std::round(k)) < 1e-12) {
    const long n = std::lround(k);
    const char* sign = n < 0 ? "-" : "";
    const long m = std::labs(n);
    if (m == 1) std::snprintf(buf, sizeof buf, "%spi/2", sign);
    else if (m % 2 == 1) std::snprintf(buf, sizeof buf, "%s%ld pi/2", sign, m);
    else if (m == 2) std::snprintf(buf, sizeof buf, "%spi", sign);
    else std::snprintf(buf, sizeof buf, "%s%ld pi", sign, m / 2);
  } else {
    std::snprintf(buf, sizeof buf, "%g", v);
  }
  return buf;
}

/// A range with its brackets: "[" / "]" closed, "(" / ")" open, e.g. "(0, pi/2]".
inline std::string formatBounds(const ParamRange& r) {
  return std::string(r.lo_open ? "(" : "[") + formatBound(r.lo) + ", " + formatBound(r.hi) + (r.hi_open ? ")" : "]");
}

}  // namespace omni_gait
