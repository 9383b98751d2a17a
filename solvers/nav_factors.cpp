#include "driftlab/solvers/nav_factors.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

#include "driftlab/core/earth.h"

namespace driftlab::solvers {

namespace {
double Weight(double sigma) { return sigma > 0.0 ? 1.0 / sigma : 0.0; }
}  // namespace

ceres::CostFunction* ImuFactor::Create(const NavInterval& m) {
  // W = L^-1 with P = L L^T. Floors on the diagonal keep a very short interval well
  // conditioned; the position floor (1 mm up to 1 s, growing with dt^2 like the model's
  // neglected second-order terms: 1.8 cm at 10 s in the preintegration test) keeps the position
  // rows (whose VRW-only sigma over 0.1 s is a micrometre) from dominating the normal equations:
  // the position enters the drift only through gravity and the Earth and transport rates.
  Eigen::Matrix<double, 9, 9> P = m.pre.covariance();
  P = 0.5 * (P + P.transpose());
  const double dt = m.pre.dt_s();
  const double pos_floor_m = kPositionFloorM * std::max(1.0, dt * dt);
  for (int i = 0; i < 9; ++i)
    P(i, i) += i < 3 ? 1e-18 : (i < 6 ? 1e-14 : pos_floor_m * pos_floor_m);
  const Eigen::LLT<Eigen::Matrix<double, 9, 9>> llt(P);
  if (llt.info() != Eigen::Success)
    throw std::invalid_argument("ImuFactor: preintegration covariance not positive definite");
  const Eigen::Matrix<double, 9, 9> W =
      llt.matrixL().solve(Eigen::Matrix<double, 9, 9>::Identity());
  return new ceres::AutoDiffCostFunction<ImuFactor, 9, 4, 3, 3, 4, 3, 3, kBiasBlock>(
      new ImuFactor(m, W));
}

ceres::CostFunction* GnssVelocityFactor::Create(const NavInterval& partial,
                                                const Vec3& lever_arm_b_m,
                                                const Eigen::Vector2d& v_en_mps,
                                                const Eigen::Matrix2d& R) {
  const Eigen::LLT<Eigen::Matrix2d> llt(R);
  if (llt.info() != Eigen::Success)
    throw std::invalid_argument("GnssVelocityFactor: R not positive definite");
  const Eigen::Matrix2d W = llt.matrixL().solve(Eigen::Matrix2d::Identity());
  return new ceres::AutoDiffCostFunction<GnssVelocityFactor, 2, 4, 3, kBiasBlock>(
      new GnssVelocityFactor(partial, lever_arm_b_m, v_en_mps, W));
}

ceres::CostFunction* NavPriorFactor::Create(const NavState& prior, const Vec3& sigma_att,
                                            double sigma_v, double sigma_pos, double m_per_rad_lat,
                                            double m_per_rad_lon) {
  const Vec3 w(Weight(sigma_att.x()), Weight(sigma_att.y()), Weight(sigma_att.z()));
  return new ceres::AutoDiffCostFunction<NavPriorFactor, 9, 4, 3, 3>(new NavPriorFactor(
      prior, w, Weight(sigma_v), Weight(sigma_pos), m_per_rad_lat, m_per_rad_lon));
}

ceres::CostFunction* BiasPriorFactor::Create(const Eigen::Matrix<double, kBiasBlock, 1>& mean,
                                             const Eigen::Matrix<double, kBiasBlock, 1>& sigma) {
  Eigen::Matrix<double, kBiasBlock, 1> w;
  for (int i = 0; i < kBiasBlock; ++i) w(i) = Weight(sigma(i));
  return new ceres::AutoDiffCostFunction<BiasPriorFactor, kBiasBlock, kBiasBlock>(
      new BiasPriorFactor(mean, w));
}

void SetNavFrameRates(const NavState& a, const NavState& b, NavInterval* m) {
  NavState s = a;
  s.lat_rad = 0.5 * (a.lat_rad + b.lat_rad);
  s.h_m = 0.5 * (a.h_m + b.h_m);
  s.v_n = 0.5 * (a.v_n + b.v_n);
  const Vec3 w_ie_n = earth::EarthRateN(s.lat_rad);
  const Vec3 w_en_n = earth::TransportRateN(s.v_n, s.lat_rad, s.h_m);
  m->w_in_n = w_ie_n + w_en_n;
  m->w_cor_n = 2.0 * w_ie_n + w_en_n;
  m->g_n = Vec3(0.0, 0.0, -earth::NormalGravity(s.lat_rad, s.h_m));
  const earth::Radii r = earth::RadiiAt(s.lat_rad);
  m->m_per_rad_lat = r.R_M + s.h_m;
  m->m_per_rad_lon = (r.R_N + s.h_m) * std::cos(s.lat_rad);
}

}  // namespace driftlab::solvers
