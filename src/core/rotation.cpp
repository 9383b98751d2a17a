#include "driftlab/core/rotation.h"

#include <cmath>

#include "driftlab/core/units.h"

namespace driftlab {

Mat3 Skew(const Vec3& a) {
  Mat3 S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

Mat3 ExpSO3(const Vec3& phi, Mat3* J_r) {
  const double angle2 = phi.squaredNorm();
  const double angle = std::sqrt(angle2);
  const Mat3 S = Skew(phi);
  double a, b, c;  // sin(x)/x, (1-cos x)/x^2, (x - sin x)/x^3
  if (angle < 1e-4) {
    a = 1.0 - angle2 / 6.0 + angle2 * angle2 / 120.0;
    b = 0.5 - angle2 / 24.0 + angle2 * angle2 / 720.0;
    c = 1.0 / 6.0 - angle2 / 120.0 + angle2 * angle2 / 5040.0;
  } else {
    a = std::sin(angle) / angle;
    b = (1.0 - std::cos(angle)) / angle2;
    c = (angle - std::sin(angle)) / (angle2 * angle);
  }
  if (J_r) *J_r = Mat3::Identity() - b * S + c * S * S;
  return Mat3::Identity() + a * S + b * S * S;
}

Quat QuatExp(const Vec3& phi) {
  const double angle = phi.norm();
  const double half = 0.5 * angle;
  // sin(half)/angle, by series near zero.
  const double k = angle < 1e-6 ? 0.5 - angle * angle / 48.0 : std::sin(half) / angle;
  return QuatFromWxyz(std::cos(half), k * phi.x(), k * phi.y(), k * phi.z());
}

Vec3 QuatLog(const Quat& q_in) {
  Quat q = q_in.normalized();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Vec3 v = q.vec();
  const double s = v.norm();
  if (s < 1e-9) return 2.0 * v / q.w();
  const double angle = 2.0 * std::atan2(s, q.w());
  return angle / s * v;
}

Vec3 LogSO3(const Mat3& C) { return QuatLog(Quat(C)); }

Mat3 DcmFromEuler(const EulerAngles& e) {
  const Mat3 Rz = Eigen::AngleAxisd(-e.heading_rad, Vec3::UnitZ()).toRotationMatrix();
  const Mat3 Rx = Eigen::AngleAxisd(e.pitch_rad, Vec3::UnitX()).toRotationMatrix();
  const Mat3 Ry = Eigen::AngleAxisd(e.roll_rad, Vec3::UnitY()).toRotationMatrix();
  return Rz * Rx * Ry;
}

EulerAngles EulerFromDcm(const Mat3& C, Mat3* J_euler_delta) {
  // C = Rz(-H) Rx(p) Ry(r). Column 1 (body Y, forward) in n: [sinH cosp, cosH cosp, sinp].
  // Row 2 (n Up) in body: [-sin r cos p, sin p, cos r cos p].
  EulerAngles e;
  const double sp = std::clamp(C(2, 1), -1.0, 1.0);
  e.pitch_rad = std::asin(sp);
  e.heading_rad = Wrap2Pi(std::atan2(C(0, 1), C(1, 1)));
  e.roll_rad = std::atan2(-C(2, 0), C(2, 2));
  if (J_euler_delta) {
    // Numerical derivative on the rotation group: small, exact enough for covariance mapping.
    const double h = 1e-7;
    for (int i = 0; i < 3; ++i) {
      Vec3 d = Vec3::Zero();
      d(i) = h;
      const EulerAngles ep = EulerFromDcm(ExpSO3(d) * C);
      const EulerAngles em = EulerFromDcm(ExpSO3(-d) * C);
      J_euler_delta->col(i) << WrapPi(ep.roll_rad - em.roll_rad) / (2 * h),
          WrapPi(ep.pitch_rad - em.pitch_rad) / (2 * h),
          WrapPi(ep.heading_rad - em.heading_rad) / (2 * h);
    }
  }
  return e;
}

Eigen::Vector2d ProjectEnToBodyHeadingOnly(double w_e, double w_n, double heading_rad) {
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  return {w_e * c - w_n * s, w_e * s + w_n * c};
}

double WrapPi(double a) {
  a = std::fmod(a + units::kPi, 2.0 * units::kPi);
  if (a <= 0.0) a += 2.0 * units::kPi;
  return a - units::kPi;
}

double Wrap2Pi(double a) {
  a = std::fmod(a, 2.0 * units::kPi);
  if (a < 0.0) a += 2.0 * units::kPi;
  return a;
}

double OrthonormalityError(const Mat3& C) {
  return (C * C.transpose() - Mat3::Identity()).cwiseAbs().maxCoeff();
}

}  // namespace driftlab
