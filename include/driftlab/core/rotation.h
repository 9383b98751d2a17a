// Rotations: DCM, Hamilton quaternion, rotation vector, and Euler angles in the project's frames
// (navigation ENU, body RFU: X right, Y forward, Z up; heading clockwise from true north).
//
// C_n_b = Rz(-heading) * Rx(pitch) * Ry(roll):
//   heading H > 0 turns the nose from north towards east, pitch > 0 raises the nose,
//   roll > 0 lowers the right wing.
// Quaternions are Hamilton, Eigen storage [x, y, z, w]; construct them only through QuatFromWxyz
// so the storage order is stated once.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace driftlab {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

struct EulerAngles {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double heading_rad = 0.0;  ///< clockwise from north, wrapped to [0, 2 pi)
};

inline Quat QuatFromWxyz(double w, double x, double y, double z) { return Quat(w, x, y, z); }

/// Skew-symmetric matrix: Skew(a) * b == a.cross(b).
Mat3 Skew(const Vec3& a);

/// Rotation vector -> DCM (Rodrigues), exact for any angle. Optional Jacobian of
/// the (right) perturbation: Exp(phi + dphi) ~= Exp(phi) * Exp(J_r * dphi).
Mat3 ExpSO3(const Vec3& phi, Mat3* J_r = nullptr);
/// Rotation vector -> unit quaternion.
Quat QuatExp(const Vec3& phi);
/// Unit quaternion -> rotation vector (angle in [0, pi]).
Vec3 QuatLog(const Quat& q);
/// DCM -> rotation vector.
Vec3 LogSO3(const Mat3& C);

/// C_n_b from Euler angles (see the file comment for the convention).
Mat3 DcmFromEuler(const EulerAngles& e);
/// Euler angles from C_n_b; heading wrapped to [0, 2 pi). Optional 3x3 Jacobian of
/// [roll, pitch, heading] with respect to a small rotation of the navigation frame
/// (C_n_b -> (I + [delta x]) C_n_b).
EulerAngles EulerFromDcm(const Mat3& C_n_b, Mat3* J_euler_delta = nullptr);

/// The paper's level-flight projection of a navigation-frame rate onto body X and Y:
/// w_xb = w_E cos H - w_N sin H, w_yb = w_E sin H + w_N cos H (C_n_b of level flight).
Eigen::Vector2d ProjectEnToBodyHeadingOnly(double w_e, double w_n, double heading_rad);

/// Wrap an angle to (-pi, pi].
double WrapPi(double a);
/// Wrap an angle to [0, 2 pi).
double Wrap2Pi(double a);

/// Largest element of |C C^T - I|: the orthonormality defect of a DCM.
double OrthonormalityError(const Mat3& C);

}  // namespace driftlab
