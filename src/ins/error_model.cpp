#include "driftlab/ins/error_model.h"

#include <cmath>

#include "driftlab/core/earth.h"

namespace driftlab {

Mat3 DriftProjectionMatrix(DriftProjection projection, const Mat3& C_n_b) {
  if (projection == DriftProjection::kFull) return C_n_b;
  // Level-flight C_n_b = Rz(-H); heading from the body Y axis in n.
  const double H = std::atan2(C_n_b(0, 1), C_n_b(1, 1));
  return Eigen::AngleAxisd(-H, Vec3::UnitZ()).toRotationMatrix();
}

void ContinuousModel(const ErrorModelOptions& o, const LinearizationPoint& p, ErrMat* F_out,
                     ErrMat* Qc_out) {
  const int n = o.num_states();
  ErrMat& F = *F_out;
  F.setZero(n, n);
  const earth::Radii R = earth::RadiiAt(p.lat_rad);
  const double rm = R.R_M + p.h_m, rn = R.R_N + p.h_m;
  const double tl = std::tan(p.lat_rad);
  const Vec3 w_ie = earth::EarthRateN(p.lat_rad);
  const Vec3 w_en = earth::TransportRateN(p.v_n, p.lat_rad, p.h_m);
  const Vec3 w_in = w_ie + w_en;

  // d(dw_en)/d(dVE, dVN): columns for dVE and dVN.
  Eigen::Matrix<double, 3, 2> D;
  D << 0.0, -1.0 / rm, 1.0 / rn, 0.0, tl / rn, 0.0;

  // Attitude rows.
  F.block<3, 3>(kPhiE, kPhiE) = -Skew(w_in);
  F.block<3, 2>(kPhiE, kDVE) = D;
  F.block<3, 3>(kPhiE, kDriftX) = -DriftProjectionMatrix(o.projection, p.C_n_b);

  // Velocity rows.
  if (o.kind == ErrorModelKind::kFull) {
    const Mat3 fx = Skew(p.f_n);  // f x Phi
    F.block<2, 3>(kDVE, kPhiE) = fx.topRows<2>();
    const Mat3 cor = -Skew(2.0 * w_ie + w_en);  // -(2 w_ie + w_en) x dV
    const Mat3 vx = Skew(p.v_n);                // -(dw_en x v) = v x dw_en
    const Eigen::Matrix<double, 3, 2> dv_rows = cor.leftCols<2>() + vx * D;
    F.block<2, 2>(kDVE, kDVE) = dv_rows.topRows<2>();
  } else {
    F(kDVE, kPhiU) = p.f_n.y();
    F(kDVE, kPhiN) = -p.gravity_mps2;
    F(kDVN, kPhiE) = p.gravity_mps2;
    F(kDVN, kPhiU) = -p.f_n.x();
  }
  if (o.accel_bias_states) {
    const Mat3 C = DriftProjectionMatrix(o.projection, p.C_n_b);
    F.block<2, 2>(kDVE, kAccelBiasX) = C.block<2, 2>(0, 0);
  }

  ErrMat& Qc = *Qc_out;
  Qc.setZero(n, n);
  const double vrw2 = o.vrw_mps_per_sqrt_s * o.vrw_mps_per_sqrt_s;
  const double arw2 = o.arw_rad_per_sqrt_s * o.arw_rad_per_sqrt_s;
  Qc(kDVE, kDVE) = Qc(kDVN, kDVN) = vrw2;
  Qc(kPhiE, kPhiE) = Qc(kPhiN, kPhiN) = Qc(kPhiU, kPhiU) = arw2;
  const double drw2 = o.drift_rw_rad_per_s_sqrt_s * o.drift_rw_rad_per_s_sqrt_s;
  for (int i = kDriftX; i <= kDriftZ; ++i) Qc(i, i) = drw2;
  if (o.accel_bias_states) {
    const double b2 = o.accel_bias_rw_mps2_sqrt_s * o.accel_bias_rw_mps2_sqrt_s;
    Qc(kAccelBiasX, kAccelBiasX) = Qc(kAccelBiasY, kAccelBiasY) = b2;
  }
}

void Discretize(const ErrMat& F, const ErrMat& Qc, double dt, ErrMat* A, ErrMat* Qd) {
  const int n = static_cast<int>(F.rows());
  const ErrMat Fdt = F * dt;
  const ErrMat Fdt2 = Fdt * Fdt;
  *A = ErrMat::Identity(n, n) + Fdt + 0.5 * Fdt2 + Fdt2 * Fdt / 6.0;
  const ErrMat FQ = F * Qc;
  const ErrMat M1 = FQ + FQ.transpose();
  const ErrMat M2 = F * M1 + M1 * F.transpose();
  *Qd = Qc * dt + M1 * (dt * dt / 2.0) + M2 * (dt * dt * dt / 6.0);
  *Qd = 0.5 * (*Qd + Qd->transpose());
}

Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxStates> VelocityMeasurementMatrix(int n) {
  Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxStates> H;
  H.setZero(2, n);
  H(0, kDVE) = 1.0;
  H(1, kDVN) = 1.0;
  return H;
}

}  // namespace driftlab
