// The residuals of the factor-graph smoother (docs/math/factor_graph.md). Parameter blocks:
//   q_n_b  (4, Eigen quaternion storage [x, y, z, w], ceres::EigenQuaternionManifold),
//   v_n    (3, ENU, m/s),   pos (3, [lat rad, lon rad, h m]),
//   bias   (6, [drift_b rad/s; accel_bias_b m/s^2], a ceres::SubsetManifold holds the parts
//           that are not estimated).
// Each residual is a functor with a templated operator() (differentiated by ceres::AutoDiff:
// the preintegration's bias Jacobians are first-order constants, everything else is exact); the
// IMU and GNSS velocity factors also have analytic versions, which the graph uses.
#pragma once

#include <ceres/autodiff_cost_function.h>
#include <ceres/loss_function.h>
#include <ceres/rotation.h>
#include <ceres/sized_cost_function.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "driftlab/solvers/imu_preintegration.h"

namespace driftlab::solvers {

inline constexpr int kBiasBlock = 6;  ///< [drift_b; accel_bias_b]
/// Floor of the IMU factor's position sigma over intervals up to 1 s (x dt^2 beyond), m.
inline constexpr double kPositionFloorM = 1e-3;

/// One preintegrated interval with the navigation-frame quantities held constant over it
/// (evaluated at the mean of its end nodes' current estimates): the rates w_in_n, the Coriolis rate
/// 2 w_ie_n + w_en_n, gravity g_n, and the metres per radian of latitude and longitude.
struct NavInterval {
  ImuPreintegration pre;
  Vec3 w_in_n = Vec3::Zero();
  Vec3 w_cor_n = Vec3::Zero();
  Vec3 g_n = Vec3::Zero();
  double m_per_rad_lat = 1.0, m_per_rad_lon = 1.0;
  Vec3 w_ib_b_end = Vec3::Zero();  ///< corrected body rate at the interval's end (lever arm)
};

/// The mechanization over one interval from node i (q_i, v_i) with the biases b:
///   q_j  = Exp(-w_in dt) q_i dR Exp(J_R_d dd)
///   dp_n = v_i dt + g dt^2 / 2 - w_cor x (2 v_i + v_j') dt^2 / 6 + C_i dP(b) - w_in x (C_i dP1(b))
///   (v_j' = v_i + g dt + C_i dV(b), the end velocity without the Coriolis part)
///   v_j  = v_i + g dt + C_i dV(b) - w_in x (C_i dV1(b)) - w_cor x dp_n
/// (dd = drift - drift0, da = accel bias - bias0; dV(b) = dV + J_V_d dd + J_V_a da, ...).
template <typename T>
void PredictInterval(const NavInterval& m, const T* q_i, const T* v_i, const T* bias,
                     Eigen::Quaternion<T>* q_j, Eigen::Matrix<T, 3, 1>* v_j,
                     Eigen::Matrix<T, 3, 1>* dp_n) {
  using V3 = Eigen::Matrix<T, 3, 1>;
  const ImuPreintegration& p = m.pre;
  const double dt = p.dt_s();
  const V3 dd = Eigen::Map<const V3>(bias) - p.drift0_b().cast<T>();
  const V3 da = Eigen::Map<const V3>(bias + 3) - p.bias0_b().cast<T>();
  const Eigen::Quaternion<T> Q_i(q_i[3], q_i[0], q_i[1], q_i[2]);
  const V3 rv = p.dR_ddrift().cast<T>() * dd;
  T wxyz[4];
  ceres::AngleAxisToQuaternion(rv.data(), wxyz);
  const Eigen::Quaternion<T> dq_corr(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
  const Eigen::Quaterniond q_frame(Eigen::AngleAxisd(
      m.w_in_n.norm() * dt, m.w_in_n.norm() > 0.0 ? Vec3(-m.w_in_n.normalized()) : Vec3::UnitZ()));
  const Eigen::Quaterniond q_dR(p.dR());
  *q_j = q_frame.cast<T>() * Q_i * q_dR.cast<T>() * dq_corr;
  const V3 dV = p.dV().cast<T>() + p.dV_ddrift().cast<T>() * dd + p.dV_dbias().cast<T>() * da;
  const V3 dV1 = p.dV1().cast<T>() + p.dV1_ddrift().cast<T>() * dd + p.dV1_dbias().cast<T>() * da;
  const V3 dP = p.dP().cast<T>() + p.dP_ddrift().cast<T>() * dd + p.dP_dbias().cast<T>() * da;
  const V3 dP1 = p.dP1().cast<T>() + p.dP1_ddrift().cast<T>() * dd + p.dP1_dbias().cast<T>() * da;
  const Eigen::Map<const V3> v(v_i);
  const V3 g = m.g_n.cast<T>(), w_in = m.w_in_n.cast<T>(), w_cor = m.w_cor_n.cast<T>();
  // The Coriolis term's double integral with the velocity taken as linear over the interval,
  // int int v = (2 v_i + v_j) dt^2 / 6, v_j here without its own Coriolis part.
  const V3 v_nc = v + g * T(dt) + Q_i * dV;
  *dp_n = v * T(dt) + g * T(0.5 * dt * dt) - w_cor.cross(T(2) * v + v_nc) * T(dt * dt / 6.0) +
          Q_i * dP - w_in.cross(Q_i * dP1);
  *v_j = v + g * T(dt) + Q_i * dV - w_in.cross(Q_i * dV1) - w_cor.cross(*dp_n);
}

/// Between consecutive nodes i, j:
///   r = W [ 2 vec(q_pred^-1 q_j);  C_i^T (v_j - v_pred);  C_i^T (dp(pos_i, pos_j) - dp_n) ]
/// dp(pos_i, pos_j) the metric ENU offset, W^T W the inverse of the preintegration covariance.
class ImuFactor {
 public:
  ImuFactor(const NavInterval& m, const Eigen::Matrix<double, 9, 9>& sqrt_info)
      : m_(m), sqrt_info_(sqrt_info) {}
  template <typename T>
  bool operator()(const T* q_i, const T* v_i, const T* pos_i, const T* q_j, const T* v_j,
                  const T* pos_j, const T* bias, T* residual) const {
    using V3 = Eigen::Matrix<T, 3, 1>;
    Eigen::Quaternion<T> q_pred;
    V3 v_pred, dp_n;
    PredictInterval(m_, q_i, v_i, bias, &q_pred, &v_pred, &dp_n);
    const Eigen::Quaternion<T> Q_i(q_i[3], q_i[0], q_i[1], q_i[2]);
    const Eigen::Quaternion<T> Q_j(q_j[3], q_j[0], q_j[1], q_j[2]);
    Eigen::Quaternion<T> e = q_pred.conjugate() * Q_j;
    Eigen::Matrix<T, 9, 1> r;
    const T s = e.w() < T(0) ? T(-2) : T(2);
    r.template head<3>() = s * e.vec();
    r.template segment<3>(3) = Q_i.conjugate() * (Eigen::Map<const V3>(v_j) - v_pred);
    V3 dp;
    dp << (pos_j[1] - pos_i[1]) * T(m_.m_per_rad_lon), (pos_j[0] - pos_i[0]) * T(m_.m_per_rad_lat),
        pos_j[2] - pos_i[2];
    r.template tail<3>() = Q_i.conjugate() * (dp - dp_n);
    Eigen::Map<Eigen::Matrix<T, 9, 1>> out(residual);
    out = sqrt_info_.cast<T>() * r;
    return true;
  }
  static ceres::CostFunction* Create(const NavInterval& m);

 private:
  const NavInterval m_;
  const Eigen::Matrix<double, 9, 9> sqrt_info_;
};

/// GNSS velocity at its time of validity t_m, in the interval after node i (t_i <= t_m; the
/// partial preintegration over (t_i, t_m] is empty when t_m = t_i), taken to the antenna:
///   r = R^-1/2 ([v_m + C_m (w_nb_b x l)]_EN - v_gnss_EN),  w_nb_b = w_ib_b - C_m^T w_in_n
/// parameter blocks (q_i, v_i, bias). Robust loss applied by the problem as today's.
class GnssVelocityFactor {
 public:
  GnssVelocityFactor(const NavInterval& partial, const Vec3& lever_arm_b_m,
                     const Eigen::Vector2d& v_en_mps, const Eigen::Matrix2d& sqrt_info)
      : m_(partial), lever_b_(lever_arm_b_m), z_(v_en_mps), sqrt_info_(sqrt_info) {}
  template <typename T>
  bool operator()(const T* q_i, const T* v_i, const T* bias, T* residual) const {
    using V3 = Eigen::Matrix<T, 3, 1>;
    Eigen::Quaternion<T> q_m;
    V3 v_m, dp_n;
    PredictInterval(m_, q_i, v_i, bias, &q_m, &v_m, &dp_n);
    const V3 w_nb_b = m_.w_ib_b_end.cast<T>() - q_m.conjugate() * m_.w_in_n.cast<T>();
    const V3 v_ant = v_m + q_m * w_nb_b.cross(lever_b_.cast<T>());
    const Eigen::Matrix<T, 2, 1> r = v_ant.template head<2>() - z_.cast<T>();
    Eigen::Map<Eigen::Matrix<T, 2, 1>> out(residual);
    out = sqrt_info_.cast<T>() * r;
    return true;
  }
  static ceres::CostFunction* Create(const NavInterval& partial, const Vec3& lever_arm_b_m,
                                     const Eigen::Vector2d& v_en_mps, const Eigen::Matrix2d& R);

 private:
  const NavInterval m_;
  const Vec3 lever_b_;
  const Eigen::Vector2d z_;
  const Eigen::Matrix2d sqrt_info_;
};

// --- the factors the graph uses: analytic Jacobians ---------------------------------------
// ImuFactor and GnssVelocityFactor above are their AutoDiff references (tests/solvers/
// factor_graph_test.cpp compares the two and checks both against numeric differentiation).
// Quaternion blocks: the Jacobian in the tangent delta of ceres::EigenQuaternionManifold
// (q <- [cos|delta|, sin|delta| delta/|delta|] q, a navigation-frame rotation by 2 delta) is
// J_delta = 2 J_theta (theta the rotation vector of C <- Exp(theta) C); Ceres multiplies the
// ambient Jacobian by the manifold's PlusJacobian P (4 x 3, P^T P = I at a unit quaternion), so
// the ambient Jacobian returned is J_delta P^T.

/// What the IMU factor keeps of its NavInterval (about 1 kB against 1.6 kB): the preintegrated
/// means and first-order bias Jacobians without the covariance (it is in the weight) and, without
/// accel_bias_states, without the accelerometer-bias Jacobians (the bias block then holds the
/// accelerometer part at bias0, so they multiply zero).
class ImuInterval {
 public:
  ImuInterval(const NavInterval& m, bool accel_bias_states);
  double dt_s() const { return dt_s_; }
  const Vec3& drift0_b() const { return drift0_b_; }
  const Vec3& bias0_b() const { return bias0_b_; }
  const Quat& q_dR() const { return q_dR_; }
  const Vec3& dV() const { return dV_; }
  const Vec3& dV1() const { return dV1_; }
  const Vec3& dP() const { return dP_; }
  const Vec3& dP1() const { return dP1_; }
  const Mat3& dR_ddrift() const { return JR_d_; }
  const Mat3& dV_ddrift() const { return JV_d_; }
  const Mat3& dV1_ddrift() const { return JV1_d_; }
  const Mat3& dP_ddrift() const { return JP_d_; }
  const Mat3& dP1_ddrift() const { return JP1_d_; }
  const Mat3& dV_dbias() const { return accel_ ? accel_->JV : Zero(); }
  const Mat3& dV1_dbias() const { return accel_ ? accel_->JV1 : Zero(); }
  const Mat3& dP_dbias() const { return accel_ ? accel_->JP : Zero(); }
  const Mat3& dP1_dbias() const { return accel_ ? accel_->JP1 : Zero(); }
  Vec3 w_in_n, w_cor_n, g_n;
  double m_per_rad_lat, m_per_rad_lon;

 private:
  static const Mat3& Zero();
  struct Accel {
    Mat3 JV, JV1, JP, JP1;
  };
  double dt_s_;
  Vec3 drift0_b_, bias0_b_;
  Quat q_dR_;
  Vec3 dV_, dV1_, dP_, dP1_;
  Mat3 JR_d_, JV_d_, JV1_d_, JP_d_, JP1_d_;
  std::unique_ptr<const Accel> accel_;
};

/// The IMU factor (the residual of ImuFactor) with analytic Jacobians.
class AnalyticImuFactor final : public ceres::SizedCostFunction<9, 4, 3, 3, 4, 3, 3, kBiasBlock> {
 public:
  AnalyticImuFactor(const NavInterval& m, const Eigen::Matrix<double, 9, 9>& sqrt_info,
                    bool accel_bias_states)
      : m_(m, accel_bias_states), sqrt_info_(sqrt_info) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;
  /// The same weight as ImuFactor::Create. Without accel_bias_states the accelerometer part of
  /// the bias block must be held at the preintegration's bias0.
  static ceres::CostFunction* Create(const NavInterval& m, bool accel_bias_states = true);

 private:
  const ImuInterval m_;
  const Eigen::Matrix<double, 9, 9> sqrt_info_;
};

/// What a GNSS velocity epoch keeps of its partial interval (t_i, t_m] (about 300 bytes inline,
/// against 1.6 kB for a NavInterval with its covariance; the frame rates, gravity and the
/// linearisation point are an IntervalFrame shared by the epochs of one node interval): the
/// increments and the first-order drift Jacobian of dV; the accelerometer-bias Jacobian of dV
/// only with accel_bias_states (otherwise the bias block holds the accelerometer part at the
/// linearisation point), and the attitude increment and its drift Jacobian only with a lever arm
/// (the attitude at t_m enters only there). The bias Jacobians of dV1, dP and dP1 enter the
/// velocity only through the navigation-frame rates (|w| < 2e-4 rad/s at aircraft speeds): over a
/// 1-s interval they move it by under 1e-9 m/s per 1e-5 rad/s of drift change, and are left out
/// (test: FactorGraphFactors.SlimGnssVelocityFactorMatchesTheFullOne).
struct VelocityInterval {
  double dt_s = 0.0;
  Vec3 dV = Vec3::Zero(), dV1 = Vec3::Zero(), dP = Vec3::Zero(), dP1 = Vec3::Zero();
  Mat3 dV_ddrift = Mat3::Zero();
};
/// The constants of one node interval, shared by the GNSS epochs between its nodes.
struct IntervalFrame {
  Vec3 w_in_n, w_cor_n, g_n, drift0_b, bias0_b;
  static IntervalFrame Of(const NavInterval& m);
};
struct VelocityIntervalLever {
  Quat q_dR;
  Mat3 dR_ddrift;
  Vec3 lever_b, w_ib_b_end;
};

/// One GNSS velocity epoch at its time of validity t_m, in the interval after node i (t_i <= t_m):
/// the residual of GnssVelocityFactor (up to the terms VelocityInterval leaves out),
///   r = ([v_m + C_m (w_nb_b x l)]_EN - v_gnss_EN) / sigma_v,
/// with analytic Jacobians in q_i (ambient, 2 x 4), v_i (2 x 3) and, off the node, the bias
/// block (2 x 6), row-major. An epoch at its node (empty partial interval) does not depend on the
/// bias.
class GnssVelocityEpoch {
 public:
  GnssVelocityEpoch(const NavInterval& partial, const Vec3& lever_arm_b_m,
                    const Eigen::Vector2d& v_en_mps, double sigma_v_mps, bool accel_bias_states);
  bool has_bias_block() const { return has_interval_; }
  double sigma_v_mps() const { return 1.0 / w_; }
  /// Any of the Jacobian pointers may be null.
  void Evaluate(const IntervalFrame& f, const double* q_i, const double* v_i, const double* bias,
                double* residual, double* J_q, double* J_v, double* J_b) const;

 private:
  bool has_interval_ = false, has_accel_ = false;
  VelocityInterval interval_;
  Mat3 dV_dbias_ = Mat3::Zero();
  std::unique_ptr<const VelocityIntervalLever> lever_;  ///< null without a lever arm
  Eigen::Vector2d z_;
  double w_;
};

/// GNSS velocity at its time of validity with analytic Jacobians: one GnssVelocityEpoch as a
/// Ceres cost function. At its node it is a factor on (q_i, v_i) only; otherwise the parameter
/// blocks are (q_i, v_i, bias). Without accel_bias_states the accelerometer part of the bias
/// block must be held constant at the preintegration's bias0.
class AnalyticGnssVelocityFactor final : public ceres::CostFunction {
 public:
  AnalyticGnssVelocityFactor(const NavInterval& partial, const Vec3& lever_arm_b_m,
                             const Eigen::Vector2d& v_en_mps, double sigma_v_mps,
                             bool accel_bias_states = true);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;
  bool has_bias_block() const { return epoch_.has_bias_block(); }
  double sigma_v_mps() const { return epoch_.sigma_v_mps(); }

 private:
  const IntervalFrame frame_;
  const GnssVelocityEpoch epoch_;
};

/// The GNSS velocity epochs inside one node interval (after its first node, before the next) as
/// one residual block on (q_i, v_i, bias): 2 rows per epoch. A 10-hour flight with 10-Hz GNSS and
/// 1-s nodes has 324,000 such epochs; one Ceres residual block each cost about 450 bytes of Ceres
/// bookkeeping and cost-function overhead beside the epoch's own data (measured with heaptrack).
/// The robust loss acts on each epoch, as a loss on a 2-row residual block would: epoch e's
/// residual is reweighted to f(s) r_e with s = |r_e|^2 and f^2 = rho(s) / s, so the cost
/// 1/2 |f r_e|^2 = 1/2 rho(s) and the gradient rho'(s) J_e^T r_e are those of the loss; the
/// Jacobian is the exact one of f(s) r_e, f (I + c r_e r_e^T) J_e with c = rho'/rho - 1/s (for
/// Huber inside its scale f = 1 and c = 0). Only the Gauss-Newton curvature of the epochs beyond
/// the scale differs from Ceres's own loss correction (test: FactorGraphFactors.
/// IntervalVelocityFactorIsTheRobustSumOfItsEpochs).
class GnssVelocityIntervalFactor final : public ceres::CostFunction {
 public:
  /// loss: not owned, may be null (no robust loss); it must outlive the factor.
  /// epochs: how many will be added (the storage is reserved once: a doubling vector would
  /// hold 16 places for 9 epochs).
  GnssVelocityIntervalFactor(const IntervalFrame& frame, const ceres::LossFunction* loss,
                             size_t epochs);
  /// Adds the epoch at the end of the partial interval (t_i, t_m], t_m > t_i.
  void Add(const NavInterval& partial, const Vec3& lever_arm_b_m, const Eigen::Vector2d& v_en_mps,
           double sigma_v_mps, bool accel_bias_states);
  size_t num_epochs() const { return epochs_.size(); }
  /// Epoch e's residual without the robust loss, in sigmas (E, N).
  Eigen::Vector2d EpochResidual(size_t e, double const* const* parameters) const;
  double epoch_sigma_v_mps(size_t e) const { return epochs_[e].sigma_v_mps(); }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  const IntervalFrame frame_;
  const ceres::LossFunction* loss_;
  std::vector<GnssVelocityEpoch> epochs_;
};

/// GNSS position of the antenna at a node: kRows = 3 (east, north, up) or 1 (height only):
///   r = ([pos offset of the node from the fix in m] + C_n_b l) / sigma
/// parameter blocks (q, pos).
template <int kRows>
class GnssPositionFactor {
 public:
  GnssPositionFactor(double lat_rad, double lon_rad, double h_m, double m_per_rad_lat,
                     double m_per_rad_lon, const Vec3& lever_arm_b_m, double sigma_m)
      : lat_(lat_rad),
        lon_(lon_rad),
        h_(h_m),
        m_lat_(m_per_rad_lat),
        m_lon_(m_per_rad_lon),
        lever_b_(lever_arm_b_m),
        w_(1.0 / sigma_m) {}
  template <typename T>
  bool operator()(const T* q, const T* pos, T* residual) const {
    using V3 = Eigen::Matrix<T, 3, 1>;
    const Eigen::Quaternion<T> Q(q[3], q[0], q[1], q[2]);
    const V3 l_n = Q * lever_b_.cast<T>();
    if (kRows == 3) {
      residual[0] = ((pos[1] - T(lon_)) * T(m_lon_) + l_n.x()) * T(w_);
      residual[1] = ((pos[0] - T(lat_)) * T(m_lat_) + l_n.y()) * T(w_);
      residual[2] = (pos[2] - T(h_) + l_n.z()) * T(w_);
    } else {
      residual[0] = (pos[2] - T(h_) + l_n.z()) * T(w_);
    }
    return true;
  }
  static ceres::CostFunction* Create(double lat_rad, double lon_rad, double h_m,
                                     double m_per_rad_lat, double m_per_rad_lon,
                                     const Vec3& lever_arm_b_m, double sigma_m) {
    return new ceres::AutoDiffCostFunction<GnssPositionFactor, kRows, 4, 3>(new GnssPositionFactor(
        lat_rad, lon_rad, h_m, m_per_rad_lat, m_per_rad_lon, lever_arm_b_m, sigma_m));
  }

 private:
  const double lat_, lon_, h_, m_lat_, m_lon_;
  const Vec3 lever_b_;
  const double w_;
};

/// Prior on the first node from the flight model: attitude in the navigation frame,
///   r = [Log(q q_prior^-1) / sigma_att;  (v - v_prior) / sigma_v;  metric offset / sigma_pos],
/// sigma_att = [tilt, tilt, heading]; a weight 0 (sigma 0) leaves that row out of the cost.
class NavPriorFactor {
 public:
  NavPriorFactor(const NavState& prior, const Vec3& w_att, double w_v, double w_pos,
                 double m_per_rad_lat, double m_per_rad_lon)
      : q_(prior.q_n_b),
        v_(prior.v_n),
        lat_(prior.lat_rad),
        lon_(prior.lon_rad),
        h_(prior.h_m),
        w_att_(w_att),
        w_v_(w_v),
        w_pos_(w_pos),
        m_lat_(m_per_rad_lat),
        m_lon_(m_per_rad_lon) {}
  template <typename T>
  bool operator()(const T* q, const T* v, const T* pos, T* residual) const {
    const Eigen::Quaternion<T> Q(q[3], q[0], q[1], q[2]);
    const Eigen::Quaternion<T> e = Q * q_.conjugate().cast<T>();
    const T s = e.w() < T(0) ? T(-2) : T(2);
    for (int i = 0; i < 3; ++i) residual[i] = s * e.vec()(i) * T(w_att_(i));
    for (int i = 0; i < 3; ++i) residual[3 + i] = (v[i] - T(v_(i))) * T(w_v_);
    residual[6] = (pos[1] - T(lon_)) * T(m_lon_ * w_pos_);
    residual[7] = (pos[0] - T(lat_)) * T(m_lat_ * w_pos_);
    residual[8] = (pos[2] - T(h_)) * T(w_pos_);
    return true;
  }
  static ceres::CostFunction* Create(const NavState& prior, const Vec3& sigma_att, double sigma_v,
                                     double sigma_pos, double m_per_rad_lat, double m_per_rad_lon);

 private:
  const Quat q_;
  const Vec3 v_;
  const double lat_, lon_, h_;
  const Vec3 w_att_;
  const double w_v_, w_pos_, m_lat_, m_lon_;
};

/// Zero velocity at a node of a stationary segment (the vehicle at rest on the ground), east and
/// north as the Kalman filter's zero-velocity update: r = v_EN / sigma; parameter block v.
class ZeroVelocityFactor {
 public:
  explicit ZeroVelocityFactor(double sigma_mps) : w_(1.0 / sigma_mps) {}
  template <typename T>
  bool operator()(const T* v, T* residual) const {
    residual[0] = v[0] * T(w_);
    residual[1] = v[1] * T(w_);
    return true;
  }
  static ceres::CostFunction* Create(double sigma_mps);

 private:
  const double w_;
};

/// A stationary segment's static drift along the body vertical up_b (the one direction of the
/// drift that zero velocity does not show: at rest it turns only the heading), as the Kalman
/// filter's once-per-segment update: r = (up_b . drift - up_b . static) / sigma; parameter block
/// the bias.
class VerticalDriftFactor {
 public:
  VerticalDriftFactor(const Vec3& up_b, double static_rad_s, double sigma_rad_s)
      : up_b_(up_b), z_(static_rad_s), w_(1.0 / sigma_rad_s) {}
  template <typename T>
  bool operator()(const T* b, T* residual) const {
    residual[0] = (T(up_b_.x()) * b[0] + T(up_b_.y()) * b[1] + T(up_b_.z()) * b[2] - T(z_)) * T(w_);
    return true;
  }
  static ceres::CostFunction* Create(const Vec3& up_b, double static_rad_s, double sigma_rad_s);

 private:
  const Vec3 up_b_;
  const double z_, w_;
};

/// Prior on the bias block: r_i = (b_i - mean_i) / sigma_i (sigma 0: no prior on b_i).
class BiasPriorFactor {
 public:
  BiasPriorFactor(const Eigen::Matrix<double, kBiasBlock, 1>& mean,
                  const Eigen::Matrix<double, kBiasBlock, 1>& weight)
      : mean_(mean), w_(weight) {}
  template <typename T>
  bool operator()(const T* b, T* residual) const {
    for (int i = 0; i < kBiasBlock; ++i) residual[i] = (b[i] - T(mean_(i))) * T(w_(i));
    return true;
  }
  static ceres::CostFunction* Create(const Eigen::Matrix<double, kBiasBlock, 1>& mean,
                                     const Eigen::Matrix<double, kBiasBlock, 1>& sigma);

 private:
  const Eigen::Matrix<double, kBiasBlock, 1> mean_, w_;
};

/// The navigation-frame constants of an interval from `a` to `b` (ENU, WGS-84), at the mean of
/// their latitudes, heights and velocities (the rates' linear change over the interval, e.g. the
/// transport rate in a turn, is then integrated to first order).
void SetNavFrameRates(const NavState& a, const NavState& b, NavInterval* m);

}  // namespace driftlab::solvers
