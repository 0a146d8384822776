// Polynomial sine and cosine for the tick's bounded arguments: within a few ulp of libm at about a
// third of its cost, branch-light, no allocation. Internal to the engine (namespace detail).
#pragma once

#include <cmath>

namespace omni_gait {
namespace detail {

/// sin(x) for |x| <= pi/2: Taylor polynomial of degree 23, truncation error below 2e-18 [1].
inline double sinPoly(double x) {
  const double z = x * x;
  return x + x * z * (-1.0 / 6 + z * (1.0 / 120 + z * (-1.0 / 5040 + z * (1.0 / 362880 +
         z * (-1.0 / 39916800 + z * (1.0 / 6227020800 + z * (-1.0 / 1307674368000 +
         z * (1.0 / 355687428096000 + z * (-1.0 / 121645100408832000 +
         z * (1.0 / 51090942171709440000.0 + z * (-1.0 / 25852016738884976640000.0)))))))))));
}

/// cos(x) for |x| <= pi/4: Taylor polynomial of degree 16, truncation error below 3e-18 [1].
inline double cosPolyQuarter(double x) {
  const double z = x * x;
  return 1.0 + z * (-0.5 + z * (1.0 / 24 + z * (-1.0 / 720 + z * (1.0 / 40320 +
         z * (-1.0 / 3628800 + z * (1.0 / 479001600 + z * (-1.0 / 87178291200 +
         z * (1.0 / 20922789888000))))))));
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
