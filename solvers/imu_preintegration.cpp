#include "driftlab/solvers/imu_preintegration.h"

#include "driftlab/core/rotation.h"

namespace driftlab::solvers {

void ImuPreintegration::Add(const ImuIncrement& inc, double share, double arw_rad_per_sqrt_s,
                            double vrw_mps_per_sqrt_s) {
  const double dt = inc.dt_s * share;
  if (!(dt > 0.0)) return;
  const Vec3 phi = inc.phi_b * share;
  const Vec3 u = inc.u_b * share;
  // d(0.5 dtheta x dvel) / d drift over this share of the record (u ~ dvel to first order).
  const Mat3 du_dd = 0.5 * dt * Skew(inc.u_b);
  Mat3 Jr;
  const Mat3 E = ExpSO3(phi, &Jr);
  const double tau_mid = dt_s_ + 0.5 * dt;

  // The increment's velocity in body i and its Jacobians (before dR_ moves on).
  const Vec3 Ru = dR_ * u;
  const Mat3 dRu_dd = -dR_ * Skew(u) * JR_d_ + dR_ * du_dd;
  const Mat3 dRu_da = -dR_ * dt;  // u = dvel - bias dt

  // Covariance of [dphi, dV, dP] (before the means move on).
  Eigen::Matrix<double, 9, 9> A = Eigen::Matrix<double, 9, 9>::Identity();
  A.block<3, 3>(0, 0) = E.transpose();
  A.block<3, 3>(3, 0) = -dR_ * Skew(u);
  A.block<3, 3>(6, 0) = -0.5 * dt * dR_ * Skew(u);
  A.block<3, 3>(6, 3) = dt * Mat3::Identity();
  Eigen::Matrix<double, 9, 3> Bg = Eigen::Matrix<double, 9, 3>::Zero(),
                              Ba = Eigen::Matrix<double, 9, 3>::Zero();
  Bg.block<3, 3>(0, 0) = Jr;
  Ba.block<3, 3>(3, 0) = dR_;
  Ba.block<3, 3>(6, 0) = 0.5 * dt * dR_;
  const double qg = arw_rad_per_sqrt_s * arw_rad_per_sqrt_s * dt;
  const double qa = vrw_mps_per_sqrt_s * vrw_mps_per_sqrt_s * dt;
  cov_ = A * cov_ * A.transpose() + qg * Bg * Bg.transpose() + qa * Ba * Ba.transpose();

  // Position and first moment use the values at the start of the increment.
  dP_ += dV_ * dt + 0.5 * dt * Ru;
  JP_d_ += JV_d_ * dt + 0.5 * dt * dRu_dd;
  JP_a_ += JV_a_ * dt + 0.5 * dt * dRu_da;
  dP1_ += dV1_ * dt + 0.5 * dt * tau_mid * Ru;
  JP1_d_ += JV1_d_ * dt + 0.5 * dt * tau_mid * dRu_dd;
  JP1_a_ += JV1_a_ * dt + 0.5 * dt * tau_mid * dRu_da;
  dV1_ += tau_mid * Ru;
  JV1_d_ += tau_mid * dRu_dd;
  JV1_a_ += tau_mid * dRu_da;
  dV_ += Ru;
  JV_d_ += dRu_dd;
  JV_a_ += dRu_da;
  // Attitude: dR <- dR Exp(phi), phi = phi0 - (d - d0) dt.
  JR_d_ = E.transpose() * JR_d_ - Jr * dt;
  dR_ = dR_ * E;
  dt_s_ += dt;
}

std::vector<ImuIncrement> MakeImuIncrements(const std::vector<ImuSample>& imu, TimeNs t0_ns,
                                            const Vec3& drift0_b, const Vec3& bias0_b) {
  std::vector<ImuIncrement> out(imu.size());
  TimeNs t_prev = t0_ns;
  Vec3 prev_dtheta = Vec3::Zero(), prev_dvel = Vec3::Zero();
  bool have_prev = false;
  for (size_t k = 0; k < imu.size(); ++k) {
    const double dt = DtSeconds(t_prev, imu[k].t_ns);
    t_prev = imu[k].t_ns;
    const Vec3 dtheta = imu[k].dtheta_b - drift0_b * dt;
    const Vec3 dvel = imu[k].dvel_b - bias0_b * dt;
    ImuIncrement& inc = out[k];
    inc.dt_s = dt;
    inc.phi_b = dtheta;
    inc.u_b = dvel + 0.5 * dtheta.cross(dvel);
    if (have_prev) {  // the mechanization's two-sample coning and sculling
      inc.phi_b += prev_dtheta.cross(dtheta) / 12.0;
      inc.u_b += (prev_dtheta.cross(dvel) + prev_dvel.cross(dtheta)) / 12.0;
    }
    prev_dtheta = dtheta;
    prev_dvel = dvel;
    have_prev = true;
  }
  return out;
}

}  // namespace driftlab::solvers
