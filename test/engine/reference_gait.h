// An independent, deliberately plain re-implementation of docs/equations.md for the tests:
// written from the equations page, not from the library's code (rotation matrices for eq. (9),
// explicit case tables), so that both must agree to round-off on any input.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>

namespace ref {

struct Params {  // Table I
  double C[28] = {0,    0.02, 0.1,  0.02, 0.03, 0,    0.02,  0,    0.3,   0.12,
                  0.17, 0.12, 0.1,  0.05, 0.015, 0.2, 0.05,  0.035, 0,    0,
                  -0.07, 3.5, 0.0085, 0.01, 0.009, 0.09, 0.008, 0};
  double t0 = 0.0, t1 = 2.3876;
};

inline double wrap(double t) {
  while (t >= M_PI) t -= 2 * M_PI;
  while (t < -M_PI) t += 2 * M_PI;
  return t;
}

// Leg Interface (1)-(9), a = b.
inline std::array<double, 6> leg(double eta, double roll, double pitch, double yaw, double froll,
                                 double fpitch) {
  Eigen::Vector3d v = (Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()) *
                       Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                          .toRotationMatrix() *
                      Eigen::Vector3d(0, 0, -1);
  Eigen::Vector3d w = Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * v;
  const double p2 = std::asin(-w.x());
  const double r2 = std::atan2(w.y(), -w.z());
  const double e = eta < 0 ? 0 : (eta > 1 ? 1 : eta);
  const double lam = std::acos(1 - e);
  return {yaw, r2, p2 - lam, 2 * lam, fpitch - p2 - lam, froll - r2};
}

struct LegOut {
  double eta, roll, pitch, yaw, froll, fpitch;
};

// Motion Pattern (10)-(19) for one leg; sigma = +1 left, -1 right.
inline LegOut pattern(const Params& P, double tau, double vx, double vy, double vphi, double sigma) {
  const double* C = P.C;
  const double t = sigma > 0 ? wrap(tau + M_PI) : tau;
  const double m = std::fmax(std::fabs(vx), std::fabs(vy));
  const double lift = t <= 0 ? std::sin(t) * (C[6] + C[7] * m) : std::sin(t) * (C[8] + C[9] * m);
  double g;
  if (t >= P.t0 && t < P.t1) {
    g = std::cos((t - P.t0) / (P.t1 - P.t0) * M_PI);
  } else if (t >= P.t1) {
    g = 2 * (t - P.t1) / (2 * M_PI - P.t1 + P.t0) - 1;
  } else {
    g = 2 * (t + 2 * M_PI - P.t1) / (2 * M_PI - P.t1 + P.t0) - 1;
  }
  const double sp = vx >= 0 ? g * vx * C[10] : g * vx * C[11];
  const double sr = -g * vy * C[12] + sigma * std::fmax(std::fabs(vy) * C[13], std::fabs(vphi) * C[14]);
  const double sy = -g * vphi * C[15] + sigma * std::fabs(vphi) * C[16];
  double tl = 0, tr = 0;
  if (tau < P.t0) tl = tau - P.t1 + 2 * M_PI;
  else if (tau > P.t1) tl = tau - P.t1;
  if (tau + M_PI < P.t0) tr = tau - P.t1 + 3 * M_PI;
  else if (tau + M_PI > P.t1) tr = tau - P.t1 + M_PI;
  const double delta = P.t0 - P.t1 + 2 * M_PI;
  const double hip = C[17] * (std::sin(tl * M_PI / delta) - std::sin(tr * M_PI / delta));
  const double lp = vx >= 0 ? vx * C[18] : vx * C[19];
  const double lr = vphi * std::fabs(vx) * C[20];
  return {C[1] + lift, sigma * C[2] + hip + sr + lr, C[3] + sp + lp, sy, sigma * C[4], C[5]};
}

// Control Interface state and one --pure tick: (20), (21)-(23), (24)-(25).
struct State {
  double vx = 0, vy = 0, vphi = 0, tau = 0;
};

inline void tick(const Params& P, State* s, double tx, double ty, double tphi, double scale) {
  const double* C = P.C;
  const double p = C[21];
  const double n = std::pow(std::pow(std::fabs(tx), p) + std::pow(std::fabs(ty), p) +
                                std::pow(std::fabs(tphi), p),
                            1 / p);
  if (n > 1) {
    tx /= n;
    ty /= n;
    tphi /= n;
  }
  auto slew = [](double v, double target, double lim) {
    double d = target - v;
    if (d > lim) d = lim;
    if (d < -lim) d = -lim;
    return v + d;
  };
  s->vx = slew(s->vx, tx, C[22] * scale);
  s->vy = slew(s->vy, ty, C[23] * scale);
  s->vphi = slew(s->vphi, tphi, C[24] * scale);
  s->tau += (C[25] + std::fabs(s->vx) * C[26] + std::fabs(s->vy) * C[27]) * scale;
  if (s->tau >= M_PI) s->tau -= 2 * M_PI;
}

}  // namespace ref
