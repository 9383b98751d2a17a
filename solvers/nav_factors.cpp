#include "driftlab/solvers/nav_factors.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

#include "driftlab/core/earth.h"
#include "driftlab/core/rotation.h"

namespace driftlab::solvers {

namespace {
double Weight(double sigma) { return sigma > 0.0 ? 1.0 / sigma : 0.0; }

using Vec6 = Eigen::Matrix<double, kBiasBlock, 1>;
using Mat36 = Eigen::Matrix<double, 3, kBiasBlock>;

/// d(ambient q) / d(tangent delta) of ceres::EigenQuaternionManifold at q (storage x, y, z, w):
/// [w I - [v x]; -v^T].
Eigen::Matrix<double, 4, 3> QuatPlusJacobian(const Quat& q) {
  Eigen::Matrix<double, 4, 3> P;
  P.topRows<3>() = q.w() * Mat3::Identity() - Skew(q.vec());
  P.row(3) = -q.vec().transpose();
  return P;
}

/// The ambient Jacobian (row-major, rows x 4) of a quaternion block from the Jacobian in the
/// rotation vector theta of a left perturbation (delta = theta / 2).
template <int kRows>
void StoreQuatJacobian(const Eigen::Matrix<double, kRows, 3>& J_theta, const Quat& q, double* out) {
  Eigen::Map<Eigen::Matrix<double, kRows, 4, Eigen::RowMajor>> J(out);
  J = 2.0 * J_theta * QuatPlusJacobian(q).transpose();
}

/// Writes a fixed-size matrix row-major into a Ceres output array.
template <typename Derived>
void StoreRowMajor(const Eigen::MatrixBase<Derived>& m, double* out) {
  using M = Eigen::Matrix<double, Derived::RowsAtCompileTime, Derived::ColsAtCompileTime,
                          Derived::ColsAtCompileTime == 1 ? Eigen::ColMajor : Eigen::RowMajor>;
  Eigen::Map<M> map(out);
  map = m;
}

/// The frame rotation Exp(-w_in dt) of PredictInterval.
Quat FrameRotation(const Vec3& w_in_n, double dt) {
  return Quat(Eigen::AngleAxisd(w_in_n.norm() * dt,
                                w_in_n.norm() > 0.0 ? Vec3(-w_in_n.normalized()) : Vec3::UnitZ()));
}

/// The quaternion of rotation vector rv as ceres::AngleAxisToQuaternion makes it, and the
/// derivatives of its vector part (3 x 3) and scalar part (1 x 3) in rv.
Quat QuatOfRotationVector(const Vec3& rv, Mat3* dvec_drv, Eigen::RowVector3d* dw_drv) {
  double wxyz[4];
  ceres::AngleAxisToQuaternion(rv.data(), wxyz);
  const double a = rv.norm();
  // vec = k(a) rv, k = sin(a/2)/a; d vec = k I + c2 rv rv^T, c2 = k'(a)/a (-1/24 at 0).
  const double k = a > 0.0 ? std::sin(0.5 * a) / a : 0.5;
  const double c2 =
      a > 1e-4 ? (0.5 * a * std::cos(0.5 * a) - std::sin(0.5 * a)) / (a * a * a) : -1.0 / 24.0;
  *dvec_drv = k * Mat3::Identity() + c2 * rv * rv.transpose();
  *dw_drv = -0.5 * k * rv.transpose();
  return Quat(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
}

/// The square-root information of an IMU factor: see ImuFactor::Create.
Eigen::Matrix<double, 9, 9> ImuSqrtInformation(const NavInterval& m) {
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
  return llt.matrixL().solve(Eigen::Matrix<double, 9, 9>::Identity());
}

}  // namespace

ceres::CostFunction* ImuFactor::Create(const NavInterval& m) {
  return new ceres::AutoDiffCostFunction<ImuFactor, 9, 4, 3, 3, 4, 3, 3, kBiasBlock>(
      new ImuFactor(m, ImuSqrtInformation(m)));
}

ImuInterval::ImuInterval(const NavInterval& m, bool accel_bias_states)
    : w_in_n(m.w_in_n),
      w_cor_n(m.w_cor_n),
      g_n(m.g_n),
      m_per_rad_lat(m.m_per_rad_lat),
      m_per_rad_lon(m.m_per_rad_lon),
      dt_s_(m.pre.dt_s()),
      drift0_b_(m.pre.drift0_b()),
      bias0_b_(m.pre.bias0_b()),
      q_dR_(m.pre.dR()),
      dV_(m.pre.dV()),
      dV1_(m.pre.dV1()),
      dP_(m.pre.dP()),
      dP1_(m.pre.dP1()),
      JR_d_(m.pre.dR_ddrift()),
      JV_d_(m.pre.dV_ddrift()),
      JV1_d_(m.pre.dV1_ddrift()),
      JP_d_(m.pre.dP_ddrift()),
      JP1_d_(m.pre.dP1_ddrift()) {
  if (accel_bias_states)
    accel_ = std::make_unique<const Accel>(
        Accel{m.pre.dV_dbias(), m.pre.dV1_dbias(), m.pre.dP_dbias(), m.pre.dP1_dbias()});
}

const Mat3& ImuInterval::Zero() {
  static const Mat3 zero = Mat3::Zero();
  return zero;
}

ceres::CostFunction* AnalyticImuFactor::Create(const NavInterval& m, bool accel_bias_states) {
  return new AnalyticImuFactor(m, ImuSqrtInformation(m), accel_bias_states);
}

// The derivation (docs/math/factor_graph.md, "Analytic Jacobians"): with a_X = C_i X(b) for
// X in dV, dV1, dP, dP1, K = dt^2 / 6 and [w x] written W,
//   dp_n = v dt + g dt^2/2 - K W_cor (3 v + g dt + a_V) + a_P - W_in a_P1
//   v_p  = v + g dt + a_V - W_in a_V1 - W_cor dp_n
// and d(C x)/d theta = -[(C x) x] for C <- Exp(theta) C.
bool AnalyticImuFactor::Evaluate(double const* const* parameters, double* residuals,
                                 double** jacobians) const {
  const ImuInterval& p = m_;
  const double dt = p.dt_s(), K = dt * dt / 6.0;
  const Eigen::Map<const Quat> q_i(parameters[0]), q_j(parameters[3]);
  const Eigen::Map<const Vec3> v_i(parameters[1]), pos_i(parameters[2]), v_j(parameters[4]),
      pos_j(parameters[5]);
  const Eigen::Map<const Vec6> b(parameters[6]);
  const Vec3 dd = b.head<3>() - p.drift0_b(), da = b.tail<3>() - p.bias0_b();
  Mat3 dvecE_drv;
  Eigen::RowVector3d dwE_drv;
  const Quat E = QuatOfRotationVector(p.dR_ddrift() * dd, &dvecE_drv, &dwE_drv);
  const Quat q_f = FrameRotation(m_.w_in_n, dt);
  const Quat A = q_f * Quat(q_i) * p.q_dR();
  const Quat q_pred = A * E;
  const Quat e = q_pred.conjugate() * Quat(q_j);
  const double s = e.w() < 0.0 ? -2.0 : 2.0;

  const Mat3 C = Quat(q_i).toRotationMatrix(), Ct = C.transpose();
  const Vec3 aV = C * (p.dV() + p.dV_ddrift() * dd + p.dV_dbias() * da);
  const Vec3 aV1 = C * (p.dV1() + p.dV1_ddrift() * dd + p.dV1_dbias() * da);
  const Vec3 aP = C * (p.dP() + p.dP_ddrift() * dd + p.dP_dbias() * da);
  const Vec3 aP1 = C * (p.dP1() + p.dP1_ddrift() * dd + p.dP1_dbias() * da);
  const Vec3 &g = m_.g_n, &w_in = m_.w_in_n, &w_cor = m_.w_cor_n;
  const Vec3 dp_n = v_i * dt + g * (0.5 * dt * dt) - w_cor.cross(3.0 * v_i + g * dt + aV) * K + aP -
                    w_in.cross(aP1);
  const Vec3 v_pred = v_i + g * dt + aV - w_in.cross(aV1) - w_cor.cross(dp_n);
  const Vec3 dp((pos_j(1) - pos_i(1)) * m_.m_per_rad_lon, (pos_j(0) - pos_i(0)) * m_.m_per_rad_lat,
                pos_j(2) - pos_i(2));
  const Vec3 ev = v_j - v_pred, ep = dp - dp_n;
  Eigen::Matrix<double, 9, 1> r;
  r << s * e.vec(), Ct * ev, Ct * ep;
  StoreRowMajor(sqrt_info_ * r, residuals);
  if (jacobians == nullptr) return true;

  using Mat93 = Eigen::Matrix<double, 9, 3>;
  const Mat3 I = Mat3::Identity();
  const Mat3 Wc = Skew(w_cor), Wi = Skew(w_in);
  const Mat3 G = e.w() * I - Skew(e.vec());  // d vec([1, a] e) / d a
  const Mat3 Cpt = q_pred.toRotationMatrix().transpose();
  Mat3 D = Mat3::Zero();  // d dp / d pos_j
  D(0, 1) = m_.m_per_rad_lon;
  D(1, 0) = m_.m_per_rad_lat;
  D(2, 2) = 1.0;
  if (jacobians[0]) {
    const Mat3 dpn = K * Wc * Skew(aV) - Skew(aP) + Wi * Skew(aP1);
    const Mat3 dvp = -Skew(aV) + Wi * Skew(aV1) - Wc * dpn;
    Mat93 J;
    J << -0.5 * s * G * Cpt * q_f.toRotationMatrix(), Ct * Skew(ev) - Ct * dvp,
        Ct * Skew(ep) - Ct * dpn;
    StoreQuatJacobian<9>(sqrt_info_ * J, Quat(q_i), jacobians[0]);
  }
  if (jacobians[1]) {
    const Mat3 dpn = dt * I - 3.0 * K * Wc;
    Mat93 J;
    J << Mat3::Zero(), -Ct * (I - Wc * dpn), -Ct * dpn;
    StoreRowMajor(sqrt_info_ * J, jacobians[1]);
  }
  if (jacobians[2]) {
    Mat93 J;
    J << Mat3::Zero(), Mat3::Zero(), -Ct * D;
    StoreRowMajor(sqrt_info_ * J, jacobians[2]);
  }
  if (jacobians[3]) {
    Mat93 J;
    J << 0.5 * s * G * Cpt, Mat3::Zero(), Mat3::Zero();
    StoreQuatJacobian<9>(sqrt_info_ * J, Quat(q_j), jacobians[3]);
  }
  if (jacobians[4]) {
    Mat93 J;
    J << Mat3::Zero(), Ct, Mat3::Zero();
    StoreRowMajor(sqrt_info_ * J, jacobians[4]);
  }
  if (jacobians[5]) {
    Mat93 J;
    J << Mat3::Zero(), Mat3::Zero(), Ct * D;
    StoreRowMajor(sqrt_info_ * J, jacobians[5]);
  }
  if (jacobians[6]) {
    // e = E^-1 e0, e0 = A^-1 q_j: vec(e) = c v0 + (-w0 I + [v0 x]) u, (c, u) = E.
    const Quat e0 = A.conjugate() * Quat(q_j);
    const Mat3 dvec_drv = e0.vec() * dwE_drv + (-e0.w() * I + Skew(e0.vec())) * dvecE_drv;
    Mat36 dV_db, dV1_db, dP_db, dP1_db;
    dV_db << C * p.dV_ddrift(), C * p.dV_dbias();
    dV1_db << C * p.dV1_ddrift(), C * p.dV1_dbias();
    dP_db << C * p.dP_ddrift(), C * p.dP_dbias();
    dP1_db << C * p.dP1_ddrift(), C * p.dP1_dbias();
    const Mat36 dpn = -K * Wc * dV_db + dP_db - Wi * dP1_db;
    const Mat36 dvp = dV_db - Wi * dV1_db - Wc * dpn;
    Eigen::Matrix<double, 9, kBiasBlock> J;
    J.topRows<3>() << s * dvec_drv * p.dR_ddrift(), Mat3::Zero();
    J.middleRows<3>(3) = -Ct * dvp;
    J.bottomRows<3>() = -Ct * dpn;
    StoreRowMajor(sqrt_info_ * J, jacobians[6]);
  }
  return true;
}

IntervalFrame IntervalFrame::Of(const NavInterval& m) {
  return IntervalFrame{m.w_in_n, m.w_cor_n, m.g_n, m.pre.drift0_b(), m.pre.bias0_b()};
}

GnssVelocityEpoch::GnssVelocityEpoch(const NavInterval& partial, const Vec3& lever_arm_b_m,
                                     const Eigen::Vector2d& v_en_mps, double sigma_v_mps,
                                     bool accel_bias_states)
    : z_(v_en_mps), w_(Weight(sigma_v_mps)) {
  if (!(sigma_v_mps > 0.0)) throw std::invalid_argument("GnssVelocityFactor: sigma_v not positive");
  const ImuPreintegration& p = partial.pre;
  const bool lever = !lever_arm_b_m.isZero();
  has_interval_ = p.dt_s() > 0.0;
  if (has_interval_) {
    interval_.dt_s = p.dt_s();
    interval_.dV = p.dV();
    interval_.dV1 = p.dV1();
    interval_.dP = p.dP();
    interval_.dP1 = p.dP1();
    interval_.dV_ddrift = p.dV_ddrift();
    has_accel_ = accel_bias_states;
    if (has_accel_) dV_dbias_ = p.dV_dbias();
  }
  if (lever)
    lever_ = std::make_unique<const VelocityIntervalLever>(VelocityIntervalLever{
        has_interval_ ? Quat(p.dR()) : Quat::Identity(),
        has_interval_ ? p.dR_ddrift() : Mat3::Zero(), lever_arm_b_m, partial.w_ib_b_end});
}

void GnssVelocityEpoch::Evaluate(const IntervalFrame& f, const double* q_i_p, const double* v_i_p,
                                 const double* bias, double* residual, double* J_q, double* J_v,
                                 double* J_b) const {
  const Eigen::Map<const Quat> q_i(q_i_p);
  const Eigen::Map<const Vec3> v_i(v_i_p);
  const Vec3& w_in_n = f.w_in_n;
  const Mat3 I = Mat3::Identity(), Wi = Skew(w_in_n);
  const Mat3 C = Quat(q_i).toRotationMatrix();
  const bool jac = J_q || J_v || J_b;
  Vec3 v_m = v_i;
  Mat3 C_m = C, C_f = I, dvm_dth = Mat3::Zero(), dvm_dv = I, drv_dd = Mat3::Zero();
  Mat36 dvm_db = Mat36::Zero();
  if (has_interval_) {
    const VelocityInterval& m = interval_;
    const double dt = m.dt_s, K = dt * dt / 6.0;
    const Eigen::Map<const Vec6> b(bias);
    const Vec3 dd = b.head<3>() - f.drift0_b;
    Vec3 bV = m.dV + m.dV_ddrift * dd;
    if (has_accel_) bV += dV_dbias_ * (b.tail<3>() - f.bias0_b);
    C_f = FrameRotation(w_in_n, dt).toRotationMatrix();
    Mat3 Jr = Mat3::Identity();
    if (lever_) {
      const Mat3 E = ExpSO3(lever_->dR_ddrift * dd, &Jr);
      C_m = C_f * C * lever_->q_dR.toRotationMatrix() * E;
    }
    const Vec3 aV = C * bV;
    const Vec3 aV1 = C * m.dV1, aP = C * m.dP, aP1 = C * m.dP1;
    const Vec3 &w_cor = f.w_cor_n, &g = f.g_n;
    const Vec3 dp_n = v_i * dt + g * (0.5 * dt * dt) - w_cor.cross(3.0 * v_i + g * dt + aV) * K +
                      aP - w_in_n.cross(aP1);
    v_m = v_i + g * dt + aV - w_in_n.cross(aV1) - w_cor.cross(dp_n);
    if (jac) {
      const Mat3 Wc = Skew(w_cor);
      const Mat3 dpn_dth = K * Wc * Skew(aV) - Skew(aP) + Wi * Skew(aP1);
      dvm_dth = -Skew(aV) + Wi * Skew(aV1) - Wc * dpn_dth;
      dvm_dv = I - Wc * (dt * I - 3.0 * K * Wc);
      Mat36 daV_db = Mat36::Zero();
      daV_db.leftCols<3>() = C * m.dV_ddrift;
      if (has_accel_) daV_db.rightCols<3>() = C * dV_dbias_;
      dvm_db = (I + K * Wc * Wc) * daV_db;
      if (lever_) drv_dd = Jr * lever_->dR_ddrift;
    }
  }
  // The antenna: v_m + C_m (w_ib_b x l) - w_in x (C_m l).
  Vec3 v_ant = v_m, Cy = Vec3::Zero(), Cl = Vec3::Zero(), y_b = Vec3::Zero();
  if (lever_) {
    y_b = lever_->w_ib_b_end.cross(lever_->lever_b);
    Cy = C_m * y_b;
    Cl = C_m * lever_->lever_b;
    v_ant += Cy - w_in_n.cross(Cl);
  }
  StoreRowMajor(w_ * (v_ant.head<2>() - z_), residual);
  if (J_q) {
    Mat3 J = dvm_dth;
    if (lever_) J += (-Skew(Cy) + Wi * Skew(Cl)) * C_f;
    StoreQuatJacobian<2>(Eigen::Matrix<double, 2, 3>(w_ * J.topRows<2>()), Quat(q_i), J_q);
  }
  if (J_v) StoreRowMajor(w_ * dvm_dv.topRows<2>(), J_v);
  if (has_interval_ && J_b) {
    Mat36 J = dvm_db;
    if (lever_) J.leftCols<3>() += (-C_m * Skew(y_b) + Wi * C_m * Skew(lever_->lever_b)) * drv_dd;
    StoreRowMajor(w_ * J.topRows<2>(), J_b);
  }
}

AnalyticGnssVelocityFactor::AnalyticGnssVelocityFactor(const NavInterval& partial,
                                                       const Vec3& lever_arm_b_m,
                                                       const Eigen::Vector2d& v_en_mps,
                                                       double sigma_v_mps, bool accel_bias_states)
    : frame_(IntervalFrame::Of(partial)),
      epoch_(partial, lever_arm_b_m, v_en_mps, sigma_v_mps, accel_bias_states) {
  set_num_residuals(2);
  mutable_parameter_block_sizes()->push_back(4);
  mutable_parameter_block_sizes()->push_back(3);
  if (epoch_.has_bias_block()) mutable_parameter_block_sizes()->push_back(kBiasBlock);
}

bool AnalyticGnssVelocityFactor::Evaluate(double const* const* parameters, double* residuals,
                                          double** jacobians) const {
  const bool bias = epoch_.has_bias_block();
  epoch_.Evaluate(frame_, parameters[0], parameters[1], bias ? parameters[2] : nullptr, residuals,
                  jacobians ? jacobians[0] : nullptr, jacobians ? jacobians[1] : nullptr,
                  jacobians && bias ? jacobians[2] : nullptr);
  return true;
}

GnssVelocityIntervalFactor::GnssVelocityIntervalFactor(const IntervalFrame& frame,
                                                       const ceres::LossFunction* loss,
                                                       size_t epochs)
    : frame_(frame), loss_(loss) {
  epochs_.reserve(epochs);
  mutable_parameter_block_sizes()->push_back(4);
  mutable_parameter_block_sizes()->push_back(3);
  mutable_parameter_block_sizes()->push_back(kBiasBlock);
}

void GnssVelocityIntervalFactor::Add(const NavInterval& partial, const Vec3& lever_arm_b_m,
                                     const Eigen::Vector2d& v_en_mps, double sigma_v_mps,
                                     bool accel_bias_states) {
  if (!(partial.pre.dt_s() > 0.0))
    throw std::invalid_argument("GnssVelocityIntervalFactor: an epoch at the node");
  epochs_.emplace_back(partial, lever_arm_b_m, v_en_mps, sigma_v_mps, accel_bias_states);
  set_num_residuals(static_cast<int>(2 * epochs_.size()));
}

Eigen::Vector2d GnssVelocityIntervalFactor::EpochResidual(size_t e,
                                                          double const* const* parameters) const {
  Eigen::Vector2d r;
  epochs_[e].Evaluate(frame_, parameters[0], parameters[1], parameters[2], r.data(), nullptr,
                      nullptr, nullptr);
  return r;
}

bool GnssVelocityIntervalFactor::Evaluate(double const* const* parameters, double* residuals,
                                          double** jacobians) const {
  constexpr int kSizes[3] = {4, 3, kBiasBlock};
  double* J[3] = {nullptr, nullptr, nullptr};
  Eigen::Matrix<double, 2, 4, Eigen::RowMajor> Jq;
  Eigen::Matrix<double, 2, 3, Eigen::RowMajor> Jv;
  Eigen::Matrix<double, 2, kBiasBlock, Eigen::RowMajor> Jb;
  double* local[3] = {Jq.data(), Jv.data(), Jb.data()};
  for (int b = 0; b < 3; ++b)
    if (jacobians && jacobians[b]) J[b] = local[b];
  for (size_t e = 0; e < epochs_.size(); ++e) {
    Eigen::Vector2d r;
    epochs_[e].Evaluate(frame_, parameters[0], parameters[1], parameters[2], r.data(), J[0], J[1],
                        J[2]);
    // The epoch's robust reweighting r <- f r, J <- f (I + c r r^T) J.
    double f = 1.0, c = 0.0;
    if (loss_) {
      const double s = r.squaredNorm();
      double rho[3];
      loss_->Evaluate(s, rho);
      if (s > 0.0 && rho[0] > 0.0) {
        f = std::sqrt(rho[0] / s);
        c = rho[1] / rho[0] - 1.0 / s;
      } else {
        f = std::sqrt(rho[1]);
      }
    }
    const Eigen::Matrix2d T = f * (Eigen::Matrix2d::Identity() + c * r * r.transpose());
    Eigen::Map<Eigen::Vector2d>(residuals + 2 * e) = f * r;
    for (int b = 0; b < 3; ++b) {
      if (!J[b]) continue;
      const int n = kSizes[b];
      using RowMat = Eigen::Matrix<double, 2, Eigen::Dynamic, Eigen::RowMajor, 2, kBiasBlock>;
      const Eigen::Map<const RowMat> Je(local[b], 2, n);
      Eigen::Map<RowMat>(jacobians[b] + 2 * e * n, 2, n) = T * Je;
    }
  }
  return true;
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

ceres::CostFunction* ZeroVelocityFactor::Create(double sigma_mps) {
  if (!(sigma_mps > 0.0)) throw std::invalid_argument("ZeroVelocityFactor: sigma not positive");
  return new ceres::AutoDiffCostFunction<ZeroVelocityFactor, 2, 3>(
      new ZeroVelocityFactor(sigma_mps));
}

ceres::CostFunction* VerticalDriftFactor::Create(const Vec3& up_b, double static_rad_s,
                                                 double sigma_rad_s) {
  if (!(sigma_rad_s > 0.0)) throw std::invalid_argument("VerticalDriftFactor: sigma not positive");
  return new ceres::AutoDiffCostFunction<VerticalDriftFactor, 1, kBiasBlock>(
      new VerticalDriftFactor(up_b, static_rad_s, sigma_rad_s));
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
