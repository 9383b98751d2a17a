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

  // Covariance of [dphi, dV, dP] (before the means move on): P <- A P A^T + qg Bg Bg^T +
  // qa Ba Ba^T with
  //   A = [E^T 0 0; M I 0; N dt I I], M = -dR [u x], N = dt M / 2,
  //   Bg = [Jr; 0; 0], Ba = [0; dR; dt dR / 2] (dR dR^T = I),
  // multiplied out block by block (a third of the dense 9 x 9 products).
  {
    using Mat39 = Eigen::Matrix<double, 3, 9>;
    const Mat3 Et = E.transpose();
    const Mat3 M = -dR_ * Skew(u);
    const Mat3 N = 0.5 * dt * M;
    Eigen::Matrix<double, 9, 9> T;  // A P
    const Mat39 P_phi = cov_.topRows<3>();
    T.topRows<3>().noalias() = Et * P_phi;
    T.middleRows<3>(3) = cov_.middleRows<3>(3);
    T.middleRows<3>(3).noalias() += M * P_phi;
    T.bottomRows<3>() = cov_.bottomRows<3>() + dt * cov_.middleRows<3>(3);
    T.bottomRows<3>().noalias() += N * P_phi;
    Eigen::Matrix<double, 9, 3> T_phi = T.leftCols<3>();
    cov_.leftCols<3>().noalias() = T_phi * E;  // (A P A^T), columns of phi: T_phi (E^T)^T
    cov_.middleCols<3>(3) = T.middleCols<3>(3);
    cov_.middleCols<3>(3).noalias() += T_phi * M.transpose();
    cov_.rightCols<3>() = T.rightCols<3>() + dt * T.middleCols<3>(3);
    cov_.rightCols<3>().noalias() += T_phi * N.transpose();
    const double qg = arw_rad_per_sqrt_s * arw_rad_per_sqrt_s * dt;
    const double qa = vrw_mps_per_sqrt_s * vrw_mps_per_sqrt_s * dt;
    cov_.topLeftCorner<3, 3>().noalias() += qg * Jr * Jr.transpose();
    cov_.block<3, 3>(3, 3).diagonal().array() += qa;
    cov_.block<3, 3>(3, 6).diagonal().array() += 0.5 * dt * qa;
    cov_.block<3, 3>(6, 3).diagonal().array() += 0.5 * dt * qa;
    cov_.block<3, 3>(6, 6).diagonal().array() += 0.25 * dt * dt * qa;
  }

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

ImuIncrement MakeImuIncrement(const std::vector<ImuSample>& imu, size_t k, TimeNs t0_ns,
                              const Vec3& drift0_b, const Vec3& bias0_b) {
  auto start = [&](size_t r) { return r == 0 ? t0_ns : imu[r - 1].t_ns; };
  const double dt = DtSeconds(start(k), imu[k].t_ns);
  const Vec3 dtheta = imu[k].dtheta_b - drift0_b * dt;
  const Vec3 dvel = imu[k].dvel_b - bias0_b * dt;
  ImuIncrement inc;
  inc.dt_s = dt;
  inc.phi_b = dtheta;
  inc.u_b = dvel + 0.5 * dtheta.cross(dvel);
  if (k > 0) {  // the mechanization's two-sample coning and sculling
    const double dt_prev = DtSeconds(start(k - 1), imu[k - 1].t_ns);
    const Vec3 prev_dtheta = imu[k - 1].dtheta_b - drift0_b * dt_prev;
    const Vec3 prev_dvel = imu[k - 1].dvel_b - bias0_b * dt_prev;
    inc.phi_b += prev_dtheta.cross(dtheta) / 12.0;
    inc.u_b += (prev_dtheta.cross(dvel) + prev_dvel.cross(dtheta)) / 12.0;
  }
  return inc;
}

std::vector<ImuIncrement> MakeImuIncrements(const std::vector<ImuSample>& imu, TimeNs t0_ns,
                                            const Vec3& drift0_b, const Vec3& bias0_b) {
  std::vector<ImuIncrement> out(imu.size());
  for (size_t k = 0; k < imu.size(); ++k)
    out[k] = MakeImuIncrement(imu, k, t0_ns, drift0_b, bias0_b);
  return out;
}

}  // namespace driftlab::solvers
