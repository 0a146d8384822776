// Fused angles (fused_angles.h): against hand-computed cases and the singular orientations, the
// quaternion form against the matrix form, their rates against finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "feedback_test_util.h"
#include "omni_gait/fused_angles.h"

using namespace omni_gait;
using namespace feedback_test;
using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

FusedAngles fusedOfQuaternion(const Quaterniond& q) {
  FusedAngles f;
  EXPECT_TRUE(fusedAngles(q, &f));
  return f;
}

}  // namespace

TEST(FusedAngles, HandComputedCases) {
  FusedAngles f = fusedAngles(Matrix3d::Identity());
  EXPECT_EQ(f.pitch, 0.0);
  EXPECT_EQ(f.roll, 0.0);
  EXPECT_EQ(f.hemisphere, 1);
  // A forward tilt is a positive rotation about y: theta = the angle, phi = 0.
  f = fusedAngles(Ry(0.3));
  EXPECT_NEAR(f.pitch, 0.3, 1e-15);
  EXPECT_NEAR(f.roll, 0.0, 1e-15);
  // A tilt to the right is a positive rotation about x.
  f = fusedAngles(Rx(0.2));
  EXPECT_NEAR(f.pitch, 0.0, 1e-15);
  EXPECT_NEAR(f.roll, 0.2, 1e-15);
  // Ry(a) Rx(b): the third row of Ry(a) is (-sin a, 0, cos a), so R31 = -sin a, R32 = cos a sin b:
  // theta = a, phi = asin(cos a sin b) (not b: fused angles are not Euler angles).
  f = fusedAngles(Ry(0.5) * Rx(0.4));
  EXPECT_NEAR(f.pitch, 0.5, 1e-15);
  EXPECT_NEAR(f.roll, std::asin(std::cos(0.5) * std::sin(0.4)), 1e-15);
  // Rx(b) Ry(a): R31 = -cos b sin a, R32 = sin b.
  f = fusedAngles(Rx(0.4) * Ry(0.5));
  EXPECT_NEAR(f.pitch, std::asin(std::cos(0.4) * std::sin(0.5)), 1e-15);
  EXPECT_NEAR(f.roll, 0.4, 1e-15);
  // A heading (yaw in the world, applied last) does not change them; a yaw about the body's own
  // axis, applied first, does not either while upright.
  const FusedAngles g = fusedAngles(Rz(2.0) * Ry(0.5) * Rx(0.4));
  EXPECT_NEAR(g.pitch, 0.5, 1e-14);
  EXPECT_NEAR(g.roll, std::asin(std::cos(0.5) * std::sin(0.4)), 1e-14);
}

TEST(FusedAngles, QuaternionAgreesWithTheMatrixAtAnyNorm) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < 1000; ++k) {
    Quaterniond q(n(rng), n(rng), n(rng), n(rng));
    const FusedAngles a = fusedAngles(q.normalized().toRotationMatrix());
    q.coeffs() *= 0.1 + 3.0 * std::fabs(n(rng));  // not normalized
    const FusedAngles b = fusedOfQuaternion(q);
    EXPECT_NEAR(a.pitch, b.pitch, 1e-12);
    EXPECT_NEAR(a.roll, b.roll, 1e-12);
    EXPECT_EQ(a.hemisphere, b.hemisphere);
    // sin^2 theta + sin^2 phi <= 1 (Allgeuer and Behnke 2015: the fused angles' domain).
    EXPECT_LE(std::pow(std::sin(b.pitch), 2) + std::pow(std::sin(b.roll), 2), 1.0 + 1e-12);
  }
}

TEST(FusedAngles, SingularOrientations) {
  // +-90 deg pitch: theta = +-pi/2, phi = 0, the boundary of the upper hemisphere (h = +1).
  FusedAngles f = fusedOfQuaternion(Quaterniond(Ry(M_PI / 2)));
  EXPECT_NEAR(f.pitch, M_PI / 2, 1e-7);
  EXPECT_NEAR(f.roll, 0.0, 1e-12);
  EXPECT_EQ(f.hemisphere, 1);
  f = fusedOfQuaternion(Quaterniond(Ry(-M_PI / 2)));
  EXPECT_NEAR(f.pitch, -M_PI / 2, 1e-7);
  f = fusedOfQuaternion(Quaterniond(Rx(M_PI / 2)));
  EXPECT_NEAR(f.roll, M_PI / 2, 1e-7);
  EXPECT_NEAR(f.pitch, 0.0, 1e-12);
  f = fusedOfQuaternion(Quaterniond(Rx(-M_PI / 2)));
  EXPECT_NEAR(f.roll, -M_PI / 2, 1e-7);
  // Beyond 90 deg the angle folds back and the hemisphere says so: pitch 100 deg = theta 80 deg, h = -1.
  f = fusedOfQuaternion(Quaterniond(Ry(M_PI / 2 + 0.1745)));
  EXPECT_NEAR(f.pitch, M_PI / 2 - 0.1745, 1e-12);
  EXPECT_EQ(f.hemisphere, -1);
  // Upside down (about x or y): theta = phi = 0, h = -1.
  for (const Matrix3d& R : {Rx(M_PI), Ry(M_PI), Matrix3d(Rz(0.7) * Rx(M_PI))}) {
    f = fusedOfQuaternion(Quaterniond(R));
    EXPECT_NEAR(f.pitch, 0.0, 1e-12);
    EXPECT_NEAR(f.roll, 0.0, 1e-12);
    EXPECT_EQ(f.hemisphere, -1);
  }
  // Exactly upside down as a quaternion (w = 0, x = 1): R33 = -1.
  f = fusedOfQuaternion(Quaterniond(0, 1, 0, 0));
  EXPECT_EQ(f.hemisphere, -1);
  // The rates stay finite at the singularities.
  Vector3d up;
  ASSERT_TRUE(upAxis(Quaterniond(Ry(M_PI / 2)), &up));
  EXPECT_TRUE(fusedRates(up, Vector3d(0.3, -0.2, 0.5)).allFinite());
  // Not an orientation: false, the output untouched.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  FusedAngles keep{0.25, -0.5, 1};
  EXPECT_FALSE(fusedAngles(Quaterniond(nan, 0, 0, 0), &keep));
  EXPECT_FALSE(fusedAngles(Quaterniond(1, inf, 0, 0), &keep));
  EXPECT_FALSE(fusedAngles(Quaterniond(0, 0, 0, 0), &keep));
  EXPECT_EQ(keep.pitch, 0.25);
  EXPECT_EQ(keep.roll, -0.5);
}

TEST(FusedAngles, RatesAreTheDerivativesOfTheAngles) {
  // R(t) = R0 exp(t [omega]x), omega in body coordinates (as a gyroscope measures it).
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const Matrix3d R0 = Rz(3 * u(rng)) * Ry(1.2 * u(rng)) * Rx(1.2 * u(rng));
    const Vector3d omega(2 * u(rng), 2 * u(rng), 2 * u(rng));
    auto at = [&](double t) {
      return fusedAngles(Matrix3d(R0 * AngleAxisd(t * omega.norm(), omega.normalized()).toRotationMatrix()));
    };
    const FusedAngles f0 = at(0.0);
    if (std::fabs(f0.pitch) > 1.4 || std::fabs(f0.roll) > 1.4 || f0.hemisphere < 0) continue;
    const double h = 1e-6;
    const FusedAngles fp = at(h), fm = at(-h);
    Vector3d up;
    ASSERT_TRUE(upAxis(Quaterniond(R0), &up));
    const Eigen::Vector2d r = fusedRates(up, omega);
    EXPECT_NEAR(r.x(), (fp.pitch - fm.pitch) / (2 * h), 1e-5) << k;
    EXPECT_NEAR(r.y(), (fp.roll - fm.roll) / (2 * h), 1e-5) << k;
  }
  // Upright, the rates are the gyroscope's y and x.
  const Eigen::Vector2d r = fusedRates(Vector3d::UnitZ(), Vector3d(0.3, -0.7, 5.0));
  EXPECT_DOUBLE_EQ(r.x(), -0.7);
  EXPECT_DOUBLE_EQ(r.y(), 0.3);
}
