#include "driftlab/core/rotation.h"

#include <gtest/gtest.h>

#include <random>

#include "driftlab/core/units.h"

namespace driftlab {
namespace {

using units::DegToRad;

TEST(Rotation, EulerRoundTripOverTheWholeRange) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> roll(-3.1, 3.1), pitch(-1.5, 1.5), hdg(0.0, 6.28);
  for (int i = 0; i < 1000; ++i) {
    EulerAngles e{roll(rng), pitch(rng), hdg(rng)};
    const EulerAngles r = EulerFromDcm(DcmFromEuler(e));
    EXPECT_NEAR(WrapPi(r.roll_rad - e.roll_rad), 0.0, 1e-12);
    EXPECT_NEAR(r.pitch_rad, e.pitch_rad, 1e-12);
    EXPECT_NEAR(WrapPi(r.heading_rad - e.heading_rad), 0.0, 1e-12);
  }
}

TEST(Rotation, EulerConventionIsEnuRfuWithHeadingClockwiseFromNorth) {
  // Heading 90 deg: the nose (body Y) points east.
  Mat3 C = DcmFromEuler({0.0, 0.0, DegToRad(90.0)});
  EXPECT_TRUE((C * Vec3::UnitY()).isApprox(Vec3::UnitX(), 1e-12));
  // Pitch up 30 deg at heading 0: the nose rises towards Up.
  C = DcmFromEuler({0.0, DegToRad(30.0), 0.0});
  EXPECT_NEAR((C * Vec3::UnitY()).z(), 0.5, 1e-12);
  // Roll 30 deg: the right wing (body X) goes down.
  C = DcmFromEuler({DegToRad(30.0), 0.0, 0.0});
  EXPECT_NEAR((C * Vec3::UnitX()).z(), -0.5, 1e-12);
}

TEST(Rotation, QuaternionExpLogRoundTrip) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    Vec3 phi(n(rng), n(rng), n(rng));
    if (phi.norm() > 3.0) phi *= 3.0 / phi.norm();
    EXPECT_TRUE(QuatLog(QuatExp(phi)).isApprox(phi, 1e-10));
    EXPECT_TRUE(LogSO3(ExpSO3(phi)).isApprox(phi, 1e-10));
    EXPECT_TRUE(QuatExp(phi).toRotationMatrix().isApprox(ExpSO3(phi), 1e-12));
  }
  const Vec3 tiny(1e-10, -2e-10, 3e-10);
  EXPECT_TRUE(QuatLog(QuatExp(tiny)).isApprox(tiny, 1e-6));
}

TEST(Rotation, HamiltonStorageOrderIsStatedOnce) {
  const Quat q = QuatFromWxyz(0.5, 0.5, 0.5, 0.5);
  EXPECT_DOUBLE_EQ(q.w(), 0.5);
  EXPECT_DOUBLE_EQ(q.coeffs()(3), 0.5);  // Eigen stores [x, y, z, w]
  // Hamilton: i*j = k.
  const Quat i = QuatFromWxyz(0, 1, 0, 0), j = QuatFromWxyz(0, 0, 1, 0);
  const Quat k = i * j;
  EXPECT_NEAR(k.z(), 1.0, 1e-15);
}

TEST(Rotation, PaperHeadingOnlyProjectionIsTheTransposeOfLevelFlightDcm) {
  for (double h_deg : {0.0, 30.0, 90.0, 135.0, 250.0, 359.0}) {
    const double H = DegToRad(h_deg);
    const Mat3 C_n_b = DcmFromEuler({0.0, 0.0, H});
    const Vec3 w_n(1.3e-5, -0.7e-5, 0.4e-5);
    const Vec3 w_b = C_n_b.transpose() * w_n;
    const Eigen::Vector2d p = ProjectEnToBodyHeadingOnly(w_n.x(), w_n.y(), H);
    EXPECT_NEAR(p.x(), w_b.x(), 1e-18) << h_deg;
    EXPECT_NEAR(p.y(), w_b.y(), 1e-18) << h_deg;
  }
}

TEST(Rotation, ExpRightJacobianMatchesCentralDifferences) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Vec3> points = {Vec3::Zero(), Vec3(1e-7, -2e-7, 5e-8), Vec3(0, 0, 3.1)};
  for (int i = 0; i < 20; ++i) points.emplace_back(n(rng), n(rng), n(rng));
  for (const Vec3& phi : points) {
    Mat3 J;
    const Mat3 C = ExpSO3(phi, &J);
    const double h = 1e-6;
    for (int c = 0; c < 3; ++c) {
      Vec3 d = Vec3::Zero();
      d(c) = h;
      // Exp(phi + d) = Exp(phi) Exp(J d)  =>  J d = Log(Exp(phi)^T Exp(phi + d)).
      const Vec3 num =
          (LogSO3(C.transpose() * ExpSO3(phi + d)) - LogSO3(C.transpose() * ExpSO3(phi - d))) /
          (2 * h);
      EXPECT_TRUE(num.isApprox(J.col(c), 1e-6) || (num - J.col(c)).norm() < 1e-8)
          << "phi=" << phi.transpose() << " col " << c;
    }
  }
}

TEST(Rotation, SkewIsTheCrossProduct) {
  const Vec3 a(1, -2, 3), b(-0.5, 4, 2);
  EXPECT_TRUE((Skew(a) * b).isApprox(a.cross(b)));
}

TEST(Rotation, OrthonormalityErrorOfAPerturbedDcm) {
  Mat3 C = DcmFromEuler({0.1, 0.2, 0.3});
  EXPECT_LT(OrthonormalityError(C), 1e-15);
  C(0, 0) += 1e-6;
  EXPECT_GT(OrthonormalityError(C), 1e-7);
}

}  // namespace
}  // namespace driftlab
