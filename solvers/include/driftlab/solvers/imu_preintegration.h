// IMU preintegration between two nodes of the factor graph (docs/math/factor_graph.md), in the
// style of Forster et al. 2017 with the rotation of the navigation frame handled to first order.
//
// Over (t_i, t_j] the body increments, corrected by a linearisation point of the gyro drift
// drift0_b and accelerometer bias bias0_b (with the mechanization's coning, sculling and rotation
// compensation, ins/strapdown.h), are summed in the body frame of t_i:
//   dR  = prod Exp(phi_k)                     (body i -> body j)
//   dV  = sum dR_k u_k                        (velocity increment, body i)
//   dV1 = sum (tau_k + dt_k / 2) dR_k u_k     (its first moment in time, for the frame rotation)
//   dP  = sum (dV_k dt_k + dR_k u_k dt_k / 2) (position increment, body i)
//   dP1 = sum (dV1_k dt_k + (tau_k + dt_k / 2) dR_k u_k dt_k / 2)   (the integral of dV1)
// with first-order Jacobians in the drift and the accelerometer bias, so a bias update moves the
// preintegrated values without re-integration (dR(d) = dR Exp(J_R_d (d - drift0_b)), and so on),
// and the covariance of [delta phi, delta V, delta P] (body frames, 9 x 9) from ARW and VRW.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "driftlab/core/nav_state.h"

namespace driftlab::solvers {

/// One IMU record ready for preintegration: the corrected rotation vector and velocity increment
/// at the linearisation point (made on demand by MakeImuIncrement: a 10-hour flight at 100 Hz
/// would hold 3.6 million, 200 MB). Their Jacobians in the drift are -dt I and 0.5 dt [u x] (the
/// rotation compensation 0.5 dtheta x dvel, to first order); the accelerometer bias enters u as
/// -dt I.
struct ImuIncrement {
  double dt_s = 0.0;
  Vec3 phi_b = Vec3::Zero();  ///< rad (coning included)
  Vec3 u_b = Vec3::Zero();    ///< m/s (sculling and rotation compensation included)
  /// Corrected body rate, rad/s.
  Vec3 w_ib_b() const { return dt_s > 0.0 ? Vec3(phi_b / dt_s) : Vec3::Zero(); }
};

class ImuPreintegration {
 public:
  ImuPreintegration() = default;
  ImuPreintegration(const Vec3& drift0_b, const Vec3& bias0_b)
      : drift0_b_(drift0_b), bias0_b_(bias0_b) {}

  /// Add the fraction `share` in (0, 1] of one record (a record split at a node time is
  /// added in two parts; increments scale linearly within the record).
  void Add(const ImuIncrement& inc, double share, double arw_rad_per_sqrt_s,
           double vrw_mps_per_sqrt_s);

  double dt_s() const { return dt_s_; }
  const Vec3& drift0_b() const { return drift0_b_; }
  const Vec3& bias0_b() const { return bias0_b_; }
  const Mat3& dR() const { return dR_; }
  const Vec3& dV() const { return dV_; }
  const Vec3& dV1() const { return dV1_; }
  const Vec3& dP() const { return dP_; }
  const Vec3& dP1() const { return dP1_; }
  const Mat3& dP1_ddrift() const { return JP1_d_; }
  const Mat3& dP1_dbias() const { return JP1_a_; }
  const Mat3& dR_ddrift() const { return JR_d_; }
  const Mat3& dV_ddrift() const { return JV_d_; }
  const Mat3& dV_dbias() const { return JV_a_; }
  const Mat3& dV1_ddrift() const { return JV1_d_; }
  const Mat3& dV1_dbias() const { return JV1_a_; }
  const Mat3& dP_ddrift() const { return JP_d_; }
  const Mat3& dP_dbias() const { return JP_a_; }
  /// Covariance of [delta phi (body j), delta V (body i), delta P (body i)].
  const Eigen::Matrix<double, 9, 9>& covariance() const { return cov_; }

 private:
  Vec3 drift0_b_ = Vec3::Zero(), bias0_b_ = Vec3::Zero();
  double dt_s_ = 0.0;
  Mat3 dR_ = Mat3::Identity();
  Vec3 dV_ = Vec3::Zero(), dV1_ = Vec3::Zero(), dP_ = Vec3::Zero(), dP1_ = Vec3::Zero();
  Mat3 JP1_d_ = Mat3::Zero(), JP1_a_ = Mat3::Zero();
  Mat3 JR_d_ = Mat3::Zero(), JV_d_ = Mat3::Zero(), JV_a_ = Mat3::Zero();
  Mat3 JV1_d_ = Mat3::Zero(), JV1_a_ = Mat3::Zero(), JP_d_ = Mat3::Zero(), JP_a_ = Mat3::Zero();
  Eigen::Matrix<double, 9, 9> cov_ = Eigen::Matrix<double, 9, 9>::Zero();
};

/// The increment of IMU record k (over (t_{k-1}, t_k], t_{-1} = t0_ns) at the linearisation
/// point (drift0_b, bias0_b), with the mechanization's two-sample coning and sculling
/// (ins/strapdown.h) from record k - 1. Computed on demand, so a pass over a long flight holds
/// no copy of its records.
ImuIncrement MakeImuIncrement(const std::vector<ImuSample>& imu, size_t k, TimeNs t0_ns,
                              const Vec3& drift0_b, const Vec3& bias0_b);

/// The increments of every IMU record of a flight (MakeImuIncrement of each).
std::vector<ImuIncrement> MakeImuIncrements(const std::vector<ImuSample>& imu, TimeNs t0_ns,
                                            const Vec3& drift0_b, const Vec3& bias0_b);

}  // namespace driftlab::solvers
