// The SINS error model (docs/design.md section 4; the paper's eq. 1 in general form), shared by the
// Kalman filter, its RTS pass and the batch smoother.
//
// State (named offsets below): [dVE, dVN, PhiE, PhiN, PhiUP, wx, wy, wz] and optionally the
// horizontal accelerometer biases [bx, by] (body axes). Phi is the platform error:
// C_n_b(computed) = (I - [Phi x]) C_n_b(true). Drifts are in body axes, rad/s; measured rate =
// true rate + drift.
//
// Full model (default):
//   Phi'   = -w_in_n x Phi + dw_en(dV) - C_n_b w_dr
//   dV'    = [f_n x Phi - (2 w_ie_n + w_en_n) x dV - dw_en(dV) x v_n]_EN + [C_n_b b_a]_EN
// with dw_en(dV) = [-dVN/(R_M+h), dVE/(R_N+h), dVE tan(lat)/(R_N+h)] and dV_U = 0.
// Paper model (eq. 1): dVE' = PhiUP f_N - g PhiN, dVN' = g PhiE - PhiUP f_E, same Phi'.
// Projection: the full C_n_b, or heading only (C_n_b of level flight, the paper's formulas).
#pragma once

#include <Eigen/Core>

#include "driftlab/core/rotation.h"

namespace driftlab {

inline constexpr int kDVE = 0, kDVN = 1, kPhiE = 2, kPhiN = 3, kPhiU = 4;
inline constexpr int kDriftX = 5, kDriftY = 6, kDriftZ = 7;
inline constexpr int kAccelBiasX = 8, kAccelBiasY = 9;
inline constexpr int kNumBaseStates = 8, kMaxStates = 10;

/// Error-state vectors and matrices: dynamic size bounded by kMaxStates, so no heap allocation.
using ErrVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStates, 1>;
using ErrMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStates, kMaxStates>;

enum class ErrorModelKind { kFull, kPaper };
enum class DriftProjection { kFull, kHeadingOnly };

struct ErrorModelOptions {
  ErrorModelKind kind = ErrorModelKind::kFull;
  DriftProjection projection = DriftProjection::kFull;
  bool accel_bias_states = false;
  double arw_rad_per_sqrt_s = 0.0;         ///< gyro white noise -> Phi
  double vrw_mps_per_sqrt_s = 0.0;         ///< accelerometer white noise -> dV
  double drift_rw_rad_per_s_sqrt_s = 0.0;  ///< optional random walk of the drifts
  double accel_bias_rw_mps2_sqrt_s = 0.0;  ///< optional random walk of the accel biases

  int num_states() const { return accel_bias_states ? kMaxStates : kNumBaseStates; }
};

/// Where the model is linearised: the mechanization's state and specific force.
struct LinearizationPoint {
  double lat_rad = 0.0;
  double h_m = 0.0;
  Vec3 v_n = Vec3::Zero();
  Vec3 f_n = Vec3::Zero();  ///< specific force in n, m/s^2
  Mat3 C_n_b = Mat3::Identity();
  double gravity_mps2 = 9.81;
};

/// Continuous-time system matrix F and the noise spectral density Qc (both n x n).
void ContinuousModel(const ErrorModelOptions& o, const LinearizationPoint& p, ErrMat* F,
                     ErrMat* Qc);

/// Drift projection to the navigation frame used by the model (full C_n_b or heading only).
Mat3 DriftProjectionMatrix(DriftProjection projection, const Mat3& C_n_b);

/// Discretise over dt: A = exp(F dt) (series to third order) and
/// Qd = int_0^dt exp(F s) Qc exp(F s)^T ds (series to third order).
void Discretize(const ErrMat& F, const ErrMat& Qc, double dt, ErrMat* A, ErrMat* Qd);

/// The measurement matrix of the velocity mismatch z = V_INS - V_GNSS (E, N): 2 x n.
Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxStates> VelocityMeasurementMatrix(int n);

}  // namespace driftlab
