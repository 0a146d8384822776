// Polynomial sine and cosine for the tick's bounded arguments: within a few ulp of libm at about a
// third of its cost, branch-light, no allocation. Internal to the engine (namespace detail).
#pragma once

#include <cmath>

namespace omni_gait {
namespace detail {

/// sin(x) for |x| <= pi/2: Taylor polynomial of degree 23, truncation error below 2e-18 [1],
/// evaluated by Estrin's scheme (powers z, z^2, z^4, z^8 of z = x^2 and the coefficient pairs in
/// parallel): about 5 multiply-add steps deep instead of Horner's 11, and the tick waits on it.
inline double sinPoly(double x) {
  const double z = x * x, z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const double p0 = -1.0 / 6 + z * (1.0 / 120), p1 = -1.0 / 5040 + z * (1.0 / 362880);
  const double p2 = -1.0 / 39916800 + z * (1.0 / 6227020800);
  const double p3 = -1.0 / 1307674368000 + z * (1.0 / 355687428096000);
  const double p4 = -1.0 / 121645100408832000 + z * (1.0 / 51090942171709440000.0);
  const double p5 = -1.0 / 25852016738884976640000.0;
  return x + x * z * ((p0 + z2 * p1) + z4 * (p2 + z2 * p3) + z8 * (p4 + z2 * p5));
}

/// cos(x) for |x| <= pi/4: Taylor polynomial of degree 16, truncation error below 3e-18 [1]
/// (Estrin's scheme, as sinPoly()).
inline double cosPolyQuarter(double x) {
  const double z = x * x, z2 = z * z, z4 = z2 * z2;
  const double p0 = -0.5 + z * (1.0 / 24), p1 = -1.0 / 720 + z * (1.0 / 40320);
  const double p2 = -1.0 / 3628800 + z * (1.0 / 479001600);
  const double p3 = -1.0 / 87178291200 + z * (1.0 / 20922789888000);
  return 1.0 + z * ((p0 + z2 * p1) + z4 * (p2 + z2 * p3));
}

/// sin(x) for |x| <= pi (the motion phase): sin(x) = sin(pi - x) folds it into [-pi/2, pi/2]
/// (pi - |x| is exact there, Sterbenz); libm beyond [1].
inline double sinPhase(double x) {
  const double a = std::fabs(x);
  if (!(a <= M_PI)) return std::sin(x);
  const double r = a > M_PI / 2 ? M_PI - a : a;
  const double s = sinPoly(r);
  return x < 0.0 ? -s : s;
}

/// cos(x) for 0 <= x <= pi: cos(x) = sin(pi/2 - x); libm beyond [1].
inline double cosHalfTurn(double x) {
  if (!(x >= 0.0 && x <= M_PI)) return std::cos(x);
  return sinPoly(M_PI / 2 - x);
}

/// sin and cos of x [rad] for the Leg Interface's angles: polynomials for |x| <= pi/4, libm
/// beyond.
inline void sinCos(double x, double* s, double* c) {
  if (!(std::fabs(x) <= M_PI / 4)) {
    *s = std::sin(x);
    *c = std::cos(x);
    return;
  }
  *s = sinPoly(x);
  *c = cosPolyQuarter(x);
}

/// sin and cos of N values at once (a loop the compiler vectorizes): the polynomials when every
/// |x| <= pi/4, sinCos() one by one otherwise.
template <int N>
inline void sinCosN(const double* x, double* s, double* c) {
  bool small = true;
  for (int i = 0; i < N; ++i) small = small && std::fabs(x[i]) <= M_PI / 4;
  if (!small) {
    for (int i = 0; i < N; ++i) sinCos(x[i], &s[i], &c[i]);
    return;
  }
  for (int i = 0; i < N; ++i) s[i] = sinPoly(x[i]);
  for (int i = 0; i < N; ++i) c[i] = cosPolyQuarter(x[i]);
}

}  // namespace detail
}  // namespace omni_gait
