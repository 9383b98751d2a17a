// The factor-graph smoother (smoother.formulation: factor_graph, issue 15): the preintegration
// against the simulated truth and its bias Jacobians against re-integration; the analytic
// Jacobians of the IMU and GNSS velocity factors against their AutoDiff references and numeric
// differentiation; on the 60-minute helicopter flight its agreement with the linear formulation
// (the exact RTS cross-check); and the flights where the linear formulation struggles: a 3600
// deg/h bias, MEMS-class drifts, 90 minutes straight and level with and without a heading prior.
#include <ceres/gradient_checker.h>
#include <ceres/loss_function.h>
#include <ceres/manifold.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "driftlab/core/earth.h"
#include "driftlab/core/rotation.h"
#include "driftlab/core/units.h"
#include "driftlab/sim/simulator.h"
#include "driftlab/solvers/factor_graph_smoother.h"
#include "driftlab/solvers/imu_preintegration.h"
#include "driftlab/solvers/nav_factors.h"
#include "driftlab/solvers/refinement.h"
#include "driftlab/solvers/smoother_estimator.h"
#include "test_util.h"

namespace driftlab::solvers {
namespace {

constexpr double kToDegH = units::kRadPerSecToDegPerHour;

double Figure(const DriftEstimate& e, const std::string& key) {
  for (const auto& [k, v] : e.diagnostics.figures)
    if (k == key) return v;
  return kNaN;
}

void Print(const char* what, const SmootherRun& r, const Vec3& truth_b) {
  const DriftEstimate& e = r.estimate;
  const Vec3 d = e.drift_b * kToDegH, s = e.sigma_b * kToDegH,
             err = (e.drift_b - truth_b) * kToDegH;
  std::printf(
      "%s: %d GN iteration(s)%s, %.1f s\n  drift [%.4f %.4f %.4f] deg/h, error [%.4f %.4f %.4f], "
      "sigma [%.4f %.4f %.4f], error/sigma [%.2f %.2f %.2f]\n",
      what, r.iterations, r.converged ? "" : " (NOT converged)", e.wall_s, d.x(), d.y(), d.z(),
      err.x(), err.y(), err.z(), s.x(), s.y(), s.z(), err.x() / s.x(), err.y() / s.y(),
      err.z() / s.z());
  for (const auto& [k, v] : e.diagnostics.figures)
    if (k.rfind("start_", 0) == 0 || k.rfind("pass_", 0) == 0 || k == "final_cost" ||
        k == "residual_blocks" || k == "chi2_per_residual" || k.rfind("gnss_", 0) == 0 ||
        k == "nodes" || k.find("_s") == k.size() - 2)
      std::printf("  %s %.6g\n", k.c_str(), v);
}

SmootherOptions FactorGraph(SmootherOptions o) {
  o.formulation = SmootherFormulation::kFactorGraph;
  return o;
}

/// Noise-free 10 minutes of the helicopter flight with a known drift: the truth at 10 Hz.
sim::SimOutput NoiseFree() {
  sim::Scenario sc = test::HeliScenario();
  sc.profile.segments.resize(4);
  sc.imu.rate_hz = 50;
  sc.imu.arw_deg_per_sqrt_h = 0.0;
  sc.imu.vrw_mps_per_sqrt_h = 0.0;
  sc.imu.gyro_drift_deg_per_h = Vec3(5.0, -3.0, 8.0);
  return sim::Simulate(sc, {});
}

/// The preintegration over (truth[i].t, truth[j].t] at the drift drift0_b.
NavInterval Preintegrate(const sim::SimOutput& s, size_t i, size_t j, const Vec3& drift0_b) {
  const std::vector<ImuIncrement> inc =
      MakeImuIncrements(s.imu, s.initial.t_ns, drift0_b, Vec3::Zero());
  NavInterval m;
  m.pre = ImuPreintegration(drift0_b, Vec3::Zero());
  SetNavFrameRates(s.truth[i], s.truth[j], &m);
  for (size_t k = 0; k < s.imu.size(); ++k) {
    if (s.imu[k].t_ns <= s.truth[i].t_ns || s.imu[k].t_ns > s.truth[j].t_ns) continue;
    m.pre.Add(inc[k], 1.0, 1e-6, 1e-5);
  }
  return m;
}

TEST(ImuPreintegration, PredictsTheTruthOverOneSecondAndTenSeconds) {
  const sim::SimOutput s = NoiseFree();
  ASSERT_GT(s.truth.size(), 5000u);
  for (const int steps : {10, 100}) {  // truth at 10 Hz: 1 s and 10 s intervals
    double max_att = 0.0, max_v = 0.0, max_p = 0.0;
    for (size_t i = 0; i + steps < s.truth.size(); i += 97) {
      const size_t j = i + steps;
      const NavInterval m = Preintegrate(s, i, j, s.drift_b);
      Eigen::Matrix<double, 6, 1> bias;
      bias << s.drift_b, Vec3::Zero();
      const NavState& a = s.truth[i];
      const NavState& b = s.truth[j];
      const double q[4] = {a.q_n_b.x(), a.q_n_b.y(), a.q_n_b.z(), a.q_n_b.w()};
      Eigen::Quaterniond q_j;
      Vec3 v_j, dp_n;
      PredictInterval(m, q, a.v_n.data(), bias.data(), &q_j, &v_j, &dp_n);
      const Vec3 dp_true((b.lon_rad - a.lon_rad) * m.m_per_rad_lon,
                         (b.lat_rad - a.lat_rad) * m.m_per_rad_lat, b.h_m - a.h_m);
      max_att = std::max(max_att, (q_j.conjugate() * b.q_n_b).vec().norm() * 2.0);
      max_v = std::max(max_v, (v_j - b.v_n).norm());
      max_p = std::max(max_p, (dp_n - dp_true).norm());
    }
    std::printf("%d s intervals: max error attitude %.3g rad, velocity %.3g m/s, position %.3g m\n",
                steps / 10, max_att, max_v, max_p);
    // Against what one second of a navigation-grade IMU's noise does (ARW 0.005 deg/sqrt(h):
    // 1.5e-6 rad; VRW 0.01 m/s/sqrt(h): 1.7e-4 m/s): the model's own error must stay below it.
    const double scale = std::sqrt(steps / 10.0);
    EXPECT_LT(max_att, 1.5e-6 * scale) << steps;
    EXPECT_LT(max_v, 1.7e-4 * scale) << steps;
    // Position: below the IMU factor's position floor (1 mm up to 1 s, x dt^2 beyond).
    const double dt = steps / 10.0;
    EXPECT_LT(max_p, kPositionFloorM * std::max(1.0, dt * dt)) << steps;
  }
}

TEST(ImuPreintegration, BiasJacobiansMatchReintegration) {
  const sim::SimOutput s = NoiseFree();
  const size_t i = 2000, j = 2010;  // one second in a turn or straight, whichever it is
  const Vec3 d0 = s.drift_b;
  const NavInterval m = Preintegrate(s, i, j, d0);
  const double h = 1e-4;  // rad/s: 20 deg/h
  Mat3 JR, JV, JP, JV1, JP1;
  for (int c = 0; c < 3; ++c) {
    const Vec3 e = Vec3::Unit(c) * h;
    const NavInterval mp = Preintegrate(s, i, j, d0 + e), mm = Preintegrate(s, i, j, d0 - e);
    JR.col(c) = (LogSO3(m.pre.dR().transpose() * mp.pre.dR()) -
                 LogSO3(m.pre.dR().transpose() * mm.pre.dR())) /
                (2 * h);
    JV.col(c) = (mp.pre.dV() - mm.pre.dV()) / (2 * h);
    JP.col(c) = (mp.pre.dP() - mm.pre.dP()) / (2 * h);
    JV1.col(c) = (mp.pre.dV1() - mm.pre.dV1()) / (2 * h);
    JP1.col(c) = (mp.pre.dP1() - mm.pre.dP1()) / (2 * h);
  }
  auto rel = [](const Mat3& a, const Mat3& b) { return (a - b).norm() / b.norm(); };
  EXPECT_LT(rel(m.pre.dR_ddrift(), JR), 1e-3);
  EXPECT_LT(rel(m.pre.dV_ddrift(), JV), 1e-3);
  EXPECT_LT(rel(m.pre.dP_ddrift(), JP), 1e-3);
  EXPECT_LT(rel(m.pre.dV1_ddrift(), JV1), 1e-3);
  EXPECT_LT(rel(m.pre.dP1_ddrift(), JP1), 1e-3);
}

// The block-wise covariance propagation of ImuPreintegration::Add against the dense 9 x 9 one
// it replaces (A P A^T + Bg Q Bg^T + Ba Q Ba^T) over 10 s of a turn.
TEST(ImuPreintegration, CovarianceMatchesTheDensePropagation) {
  const sim::SimOutput s = NoiseFree();
  const double arw = 1e-6, vrw = 1e-5;
  const std::vector<ImuIncrement> inc =
      MakeImuIncrements(s.imu, s.initial.t_ns, s.drift_b, Vec3::Zero());
  ImuPreintegration pre(s.drift_b, Vec3::Zero());
  Eigen::Matrix<double, 9, 9> P = Eigen::Matrix<double, 9, 9>::Zero();
  Mat3 dR = Mat3::Identity();
  for (size_t k = 1000; k < 1500; ++k) {
    const double share = k == 1000 ? 0.3 : 1.0;  // a split record as at a node
    const double dt = inc[k].dt_s * share;
    const Vec3 phi = inc[k].phi_b * share, u = inc[k].u_b * share;
    Mat3 Jr;
    const Mat3 E = ExpSO3(phi, &Jr);
    Eigen::Matrix<double, 9, 9> A = Eigen::Matrix<double, 9, 9>::Identity();
    A.block<3, 3>(0, 0) = E.transpose();
    A.block<3, 3>(3, 0) = -dR * Skew(u);
    A.block<3, 3>(6, 0) = -0.5 * dt * dR * Skew(u);
    A.block<3, 3>(6, 3) = dt * Mat3::Identity();
    Eigen::Matrix<double, 9, 3> Bg = Eigen::Matrix<double, 9, 3>::Zero(), Ba = Bg;
    Bg.block<3, 3>(0, 0) = Jr;
    Ba.block<3, 3>(3, 0) = dR;
    Ba.block<3, 3>(6, 0) = 0.5 * dt * dR;
    P = A * P * A.transpose() + arw * arw * dt * Bg * Bg.transpose() +
        vrw * vrw * dt * Ba * Ba.transpose();
    dR = dR * E;
    pre.Add(inc[k], share, arw, vrw);
  }
  const double err = (pre.covariance() - P).norm() / P.norm();
  std::printf("covariance, block-wise against dense: relative difference %.2g\n", err);
  EXPECT_LT(err, 1e-12);
}

// --- analytic Jacobians of the IMU and GNSS velocity factors ---

/// The tangent-space Jacobians (J_ambient x PlusJacobian) of a cost function at a point.
std::vector<Eigen::MatrixXd> TangentJacobians(const ceres::CostFunction& f,
                                              const std::vector<const double*>& params,
                                              const std::vector<const ceres::Manifold*>& man) {
  const int rows = f.num_residuals();
  const std::vector<int32_t>& sizes = f.parameter_block_sizes();
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> amb;
  std::vector<double*> jp;
  for (const int32_t s : sizes) amb.emplace_back(rows, s);
  for (auto& a : amb) jp.push_back(a.data());
  Eigen::VectorXd r(rows);
  EXPECT_TRUE(f.Evaluate(params.data(), r.data(), jp.data()));
  std::vector<Eigen::MatrixXd> out;
  for (size_t b = 0; b < sizes.size(); ++b) {
    if (man[b] == nullptr) {
      out.emplace_back(amb[b]);
      continue;
    }
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> P(man[b]->AmbientSize(),
                                                                             man[b]->TangentSize());
    man[b]->PlusJacobian(params[b], P.data());
    out.emplace_back(amb[b] * P);
  }
  return out;
}

/// Row by row against the row's largest entry (the whitened rows hold entries of 1e6 and more,
/// where central differences leave ~1e-10 of round-off on the zeros): max relative error.
double RowRelativeError(const Eigen::MatrixXd& J, const Eigen::MatrixXd& ref) {
  double worst = 0.0;
  for (int r = 0; r < J.rows(); ++r) {
    const double scale = std::max(1e-12, ref.row(r).cwiseAbs().maxCoeff());
    worst = std::max(worst, (J.row(r) - ref.row(r)).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

/// A point of the 1-s interval (truth[i], truth[j]) away from the truth: the residuals are
/// not zero, the bias is off its linearisation point.
struct FactorPoint {
  double q_i[4], v_i[3], p_i[3], q_j[4], v_j[3], p_j[3], b[kBiasBlock];
};

FactorPoint PointNear(const NavState& a, const NavState& b, const Vec3& drift0_b) {
  FactorPoint x;
  const Quat qa = QuatExp(Vec3(2e-3, -1e-3, 3e-3)) * a.q_n_b;
  const Quat qb = QuatExp(Vec3(-1e-3, 2e-3, 1e-3)) * b.q_n_b;
  const Quat* q[2] = {&qa, &qb};
  double* qo[2] = {x.q_i, x.q_j};
  for (int k = 0; k < 2; ++k) {
    qo[k][0] = q[k]->x();
    qo[k][1] = q[k]->y();
    qo[k][2] = q[k]->z();
    qo[k][3] = q[k]->w();
  }
  for (int i = 0; i < 3; ++i) {
    x.v_i[i] = a.v_n(i) + 0.1 * (i + 1);
    x.v_j[i] = b.v_n(i) - 0.05 * (i + 1);
  }
  x.p_i[0] = a.lat_rad + 1e-6;
  x.p_i[1] = a.lon_rad - 2e-6;
  x.p_i[2] = a.h_m + 3.0;
  x.p_j[0] = b.lat_rad - 1e-6;
  x.p_j[1] = b.lon_rad + 1e-6;
  x.p_j[2] = b.h_m - 2.0;
  const Vec3 dd(3e-5, -2e-5, 4e-5);  // rad/s: 6 to 8 deg/h off the linearisation point
  for (int i = 0; i < 3; ++i) {
    x.b[i] = drift0_b(i) + dd(i);
    x.b[3 + i] = i < 2 ? 2e-3 * (i + 1) : 0.0;  // m/s^2
  }
  return x;
}

TEST(FactorGraphFactors, AnalyticImuFactorMatchesAutoDiffAndNumericDifferentiation) {
  const sim::SimOutput s = NoiseFree();
  ceres::EigenQuaternionManifold qm;
  const std::vector<const ceres::Manifold*> man = {&qm,     nullptr, nullptr, &qm,
                                                   nullptr, nullptr, nullptr};
  for (const size_t i : {2000u, 3500u}) {
    const size_t j = i + 10;  // 1 s
    const NavInterval m = Preintegrate(s, i, j, s.drift_b);
    const FactorPoint x = PointNear(s.truth[i], s.truth[j], s.drift_b);
    const std::vector<const double*> params = {x.q_i, x.v_i, x.p_i, x.q_j, x.v_j, x.p_j, x.b};
    const std::unique_ptr<ceres::CostFunction> ad(ImuFactor::Create(m));
    const std::unique_ptr<ceres::CostFunction> an(AnalyticImuFactor::Create(m));
    Eigen::Matrix<double, 9, 1> r_ad, r_an;
    ASSERT_TRUE(ad->Evaluate(params.data(), r_ad.data(), nullptr));
    ASSERT_TRUE(an->Evaluate(params.data(), r_an.data(), nullptr));
    EXPECT_LT((r_an - r_ad).norm(), 1e-9 * r_ad.norm()) << r_an.transpose() << "\n"
                                                        << r_ad.transpose();
    const std::vector<Eigen::MatrixXd> J_ad = TangentJacobians(*ad, params, man);
    const std::vector<Eigen::MatrixXd> J_an = TangentJacobians(*an, params, man);
    for (size_t b = 0; b < J_ad.size(); ++b) {
      const double err = RowRelativeError(J_an[b], J_ad[b]);
      std::printf("IMU factor at %zu, block %zu: analytic vs AutoDiff %.2g\n", i, b, err);
      EXPECT_LT(err, 1e-9) << "block " << b << "\n" << J_an[b] << "\n\n" << J_ad[b];
    }
    ceres::NumericDiffOptions nd;
    const ceres::GradientChecker checker(an.get(), &man, nd);
    ceres::GradientChecker::ProbeResults res;
    checker.Probe(params.data(), 1e-6, &res);
    ASSERT_TRUE(res.return_value);
    for (size_t b = 0; b < params.size(); ++b) {
      const double err = RowRelativeError(res.local_jacobians[b], res.local_numeric_jacobians[b]);
      std::printf("IMU factor at %zu, block %zu: analytic vs numeric %.2g\n", i, b, err);
      EXPECT_LT(err, 1e-5) << "block " << b;
    }
  }
}

TEST(FactorGraphFactors, SlimGnssVelocityFactorMatchesTheFullOne) {
  const sim::SimOutput s = NoiseFree();
  ceres::EigenQuaternionManifold qm;
  const Vec3 lever(0.4, 1.2, -0.3);
  const double sigma = 0.05;
  for (const size_t i : {2000u, 3500u}) {
    for (const size_t j : {i, i + 9}) {  // at the node; 0.9 s after it
      NavInterval m = Preintegrate(s, i, j, s.drift_b);
      m.w_ib_b_end = Vec3(0.05, -0.02, 0.3);
      const FactorPoint x = PointNear(s.truth[i], s.truth[j], s.drift_b);
      const Eigen::Vector2d z = s.truth[j].v_n.head<2>() + Eigen::Vector2d(0.02, -0.03);
      const std::unique_ptr<ceres::CostFunction> ad(
          GnssVelocityFactor::Create(m, lever, z, Eigen::Matrix2d::Identity() * sigma * sigma));
      const AnalyticGnssVelocityFactor an(m, lever, z, sigma);
      EXPECT_EQ(an.has_bias_block(), j > i);
      const std::vector<const double*> params = {x.q_i, x.v_i, x.b};
      const std::vector<const ceres::Manifold*> man = {&qm, nullptr, nullptr};
      Eigen::Vector2d r_ad, r_an;
      ASSERT_TRUE(ad->Evaluate(params.data(), r_ad.data(), nullptr));
      ASSERT_TRUE(an.Evaluate(params.data(), r_an.data(), nullptr));
      // The terms left out (the bias Jacobians of dV1, dP, dP1, which enter through the frame
      // rates |w| ~ 1e-4 rad/s): 7e-6 sigma here, with the bias 8 deg/h off its linearisation
      // point (where an outer pass would already redo the preintegration).
      std::printf("GNSS factor %zu-%zu: residual difference %.2g sigma\n", i, j,
                  (r_an - r_ad).norm());
      EXPECT_LT((r_an - r_ad).norm(), 2e-5);
      const size_t nb = an.has_bias_block() ? 3 : 2;
      const std::vector<const double*> p(params.begin(), params.begin() + nb);
      const std::vector<const ceres::Manifold*> mm(man.begin(), man.begin() + nb);
      const std::vector<Eigen::MatrixXd> J_ad = TangentJacobians(*ad, params, man);
      const std::vector<Eigen::MatrixXd> J_an = TangentJacobians(an, p, mm);
      for (size_t b = 0; b < nb; ++b) {
        const double err = RowRelativeError(J_an[b], J_ad[b]);
        std::printf("GNSS factor %zu-%zu, block %zu: analytic vs AutoDiff %.2g\n", i, j, b, err);
        // The bias block: the same left-out terms, relative ~|w| dt (8e-5 measured); a wrong
        // term would be O(1).
        EXPECT_LT(err, b == 2 ? 3e-4 : 1e-6) << "block " << b << "\n"
                                             << J_an[b] << "\n\n"
                                             << J_ad[b];
      }
      if (nb == 2) {
        EXPECT_EQ(J_ad[2].norm(), 0.0);  // at the node the bias does not enter
      }
      ceres::NumericDiffOptions nd;
      const ceres::GradientChecker checker(&an, &mm, nd);
      ceres::GradientChecker::ProbeResults res;
      checker.Probe(p.data(), 1e-6, &res);
      ASSERT_TRUE(res.return_value);
      for (size_t b = 0; b < nb; ++b) {
        const double err = RowRelativeError(res.local_jacobians[b], res.local_numeric_jacobians[b]);
        std::printf("GNSS factor %zu-%zu, block %zu: analytic vs numeric %.2g\n", i, j, b, err);
        EXPECT_LT(err, 1e-6) << "block " << b;
      }
    }
  }
}

TEST(FactorGraphFactors, IntervalVelocityFactorIsTheRobustSumOfItsEpochs) {
  // Three GNSS epochs 0.3, 0.6 and 0.9 s after the node, the last one 1 m/s (20 sigma) off:
  // the interval factor against three single-epoch factors under Ceres's own Huber loss.
  const sim::SimOutput s = NoiseFree();
  ceres::EigenQuaternionManifold qm;
  const Vec3 lever(0.4, 1.2, -0.3);
  const double sigma = 0.05, scale = 2.0;
  const size_t i = 2000;
  const NavInterval frame = Preintegrate(s, i, i + 10, s.drift_b);
  const FactorPoint x = PointNear(s.truth[i], s.truth[i + 10], s.drift_b);
  const std::vector<const double*> params = {x.q_i, x.v_i, x.b};
  const std::vector<const ceres::Manifold*> man = {&qm, nullptr, nullptr};
  const ceres::HuberLoss huber(scale);
  double fd_error[3] = {0.0, 0.0, 0.0};
  for (const bool robust : {false, true}) {
    GnssVelocityIntervalFactor interval(IntervalFrame::Of(frame), robust ? &huber : nullptr, 3);
    double cost_singles = 0.0;
    Eigen::VectorXd gradient_singles = Eigen::VectorXd::Zero(3 + 3 + kBiasBlock);
    Eigen::VectorXd r_singles(6);
    std::vector<Eigen::MatrixXd> J_singles(3);
    for (int e = 0; e < 3; ++e) {
      const size_t j = i + 3 * (e + 1);
      NavInterval m = Preintegrate(s, i, j, s.drift_b);
      m.w_in_n = frame.w_in_n;  // the interval's constants
      m.w_cor_n = frame.w_cor_n;
      m.g_n = frame.g_n;
      m.w_ib_b_end = Vec3(0.05, -0.02, 0.3);
      // z: the predicted antenna velocity at this point (a factor with z = 0 gives it) 0.7 sigma
      // off, the last one 1 m/s (20 sigma) off.
      Eigen::Vector2d z = Eigen::Vector2d::Zero();
      {
        const AnalyticGnssVelocityFactor at_zero(m, lever, z, sigma);
        ASSERT_TRUE(at_zero.Evaluate(params.data(), z.data(), nullptr));
        z *= sigma;
      }
      z += Eigen::Vector2d(0.02, -0.03);
      if (e == 2) z.x() += 1.0;
      interval.Add(m, lever, z, sigma, true);
      const AnalyticGnssVelocityFactor single(m, lever, z, sigma);
      Eigen::Vector2d r;
      ASSERT_TRUE(single.Evaluate(params.data(), r.data(), nullptr));
      const std::vector<Eigen::MatrixXd> J = TangentJacobians(single, params, man);
      double rho[3] = {r.squaredNorm(), 1.0, 0.0};
      if (robust) huber.Evaluate(r.squaredNorm(), rho);
      cost_singles += 0.5 * rho[0];
      Eigen::MatrixXd Jall(2, 3 + 3 + kBiasBlock);
      Jall << J[0], J[1], J[2];
      gradient_singles += rho[1] * Jall.transpose() * r;
      r_singles.segment<2>(2 * e) = r;
      for (int b = 0; b < 3; ++b) {
        J_singles[b].conservativeResize(2 * (e + 1), J[b].cols());
        J_singles[b].bottomRows(2) = J[b];
      }
    }
    ASSERT_EQ(interval.num_residuals(), 6);
    ASSERT_EQ(interval.num_epochs(), 3u);
    Eigen::VectorXd r(6);
    ASSERT_TRUE(interval.Evaluate(params.data(), r.data(), nullptr));
    const std::vector<Eigen::MatrixXd> J = TangentJacobians(interval, params, man);
    Eigen::MatrixXd Jall(6, 3 + 3 + kBiasBlock);
    Jall << J[0], J[1], J[2];
    const double cost = 0.5 * r.squaredNorm();
    std::printf("interval factor (%s): cost %.6g, singles %.6g; the outlier's NIS %.1f\n",
                robust ? "Huber" : "no loss", cost, cost_singles,
                r_singles.segment<2>(4).squaredNorm());
    ASSERT_GT(r_singles.segment<2>(4).norm(), 3.0 * scale);  // the outlier is beyond the scale
    ASSERT_LT(r_singles.head<4>().norm(), scale);            // the others inside
    EXPECT_NEAR(cost, cost_singles, 1e-12 * cost_singles);
    EXPECT_LT((Jall.transpose() * r - gradient_singles).norm(), 1e-9 * gradient_singles.norm());
    for (int e = 0; e < 3; ++e)
      EXPECT_EQ(interval.EpochResidual(static_cast<size_t>(e), params.data()),
                Eigen::Vector2d(r_singles.segment<2>(2 * e)));
    if (!robust) {
      EXPECT_LT((r - r_singles).norm(), 1e-12 * r.norm());
      for (int b = 0; b < 3; ++b) EXPECT_LT(RowRelativeError(J[b], J_singles[b]), 1e-12);
    } else {
      // Inside the scale the epochs are untouched; the outlier is scaled down.
      EXPECT_LT((r.head<4>() - r_singles.head<4>()).norm(), 1e-12 * r.norm());
      EXPECT_LT(r.tail<2>().norm(), 0.5 * r_singles.tail<2>().norm());
    }
    // The Jacobian is the exact one of the reweighted residual: central differences in the
    // tangent of each block.
    for (int blk = 0; blk < 3; ++blk) {
      const int n = blk == 0 ? 3 : (blk == 1 ? 3 : kBiasBlock);
      Eigen::MatrixXd J_num(6, n);
      for (int c = 0; c < n; ++c) {
        Eigen::VectorXd r_side[2] = {Eigen::VectorXd(6), Eigen::VectorXd(6)};
        for (int side = 0; side < 2; ++side) {
          FactorPoint y = x;
          const double sign = side == 0 ? 1.0 : -1.0;
          double h = 0.0;
          if (blk == 0) {
            h = 1e-6;
            double delta[3] = {0.0, 0.0, 0.0};
            delta[c] = sign * h;
            qm.Plus(x.q_i, delta, y.q_i);
          } else {
            double* v = blk == 1 ? y.v_i : y.b;
            const double x0 = blk == 1 ? x.v_i[c] : x.b[c];
            h = 1e-6 * std::max(1e-3, std::abs(x0));
            v[c] = x0 + sign * h;
          }
          const std::vector<const double*> py = {y.q_i, y.v_i, y.b};
          ASSERT_TRUE(interval.Evaluate(py.data(), r_side[side].data(), nullptr));
          if (side == 1) J_num.col(c) = (r_side[0] - r_side[1]) / (2.0 * h);
        }
      }
      const double err = RowRelativeError(J[blk], J_num);
      std::printf("interval factor (%s), block %d: analytic vs numeric %.2g\n",
                  robust ? "Huber" : "no loss", blk, err);
      // These differences' own error (1e-5 on the bias block's small entries) is what the
      // stacked single factors show without the loss (their Jacobians match Ceres's gradient
      // checker to 1e-12 above); the loss must add nothing to it.
      if (!robust) {
        fd_error[blk] = err;
        EXPECT_LT(err, 1e-4) << "block " << blk << "\n" << J[blk] << "\n\n" << J_num;
      } else {
        EXPECT_LT(err, 2.0 * fd_error[blk] + 1e-9) << "block " << blk << "\n"
                                                   << J[blk] << "\n\n"
                                                   << J_num;
      }
    }
  }
}

// --- whole flights ---

struct FlightRun {
  sim::SimOutput sim;
  SmootherRun run;
};

TEST(FactorGraphSmoother, SixtyMinuteHeliAgreesWithLinearWithinAFifthSigma) {
  sim::Scenario sc = test::HeliScenario();
  sc.imu.rate_hz = 50;
  const sim::SimOutput sim = sim::Simulate(sc, {});
  const Flight flight = sim::ToFlight(sim);
  SmootherOptions o = test::SmootherNoiseOf(sc);
  o.prior_heading_sigma_deg = 0.5;
  const SmootherRun lin = RunSmoother(flight, o);
  const SmootherRun fg = RunSmoother(flight, FactorGraph(o));
  Print("linear", lin, sim.drift_b);
  Print("factor graph", fg, sim.drift_b);
  ASSERT_TRUE(lin.converged);
  ASSERT_TRUE(fg.converged);
  for (const SmootherRun* r : {&lin, &fg}) {  // today's bounds (smoother_heli_test.cpp)
    const Vec3 err = (r->estimate.drift_b - sim.drift_b) * kToDegH;
    const Vec3 sigma = r->estimate.sigma_b * kToDegH;
    EXPECT_LT(std::abs(err.x()), 0.05);
    EXPECT_LT(std::abs(err.y()), 0.05);
    EXPECT_LT(std::abs(err.z()), 0.2);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT(std::abs(err(i)), 3.0 * sigma(i)) << "axis " << i;
      EXPECT_GT(sigma(i), 0.002) << "axis " << i;
      EXPECT_LT(sigma(i), 0.015) << "axis " << i;
    }
  }
  for (int i = 0; i < 3; ++i) {
    const double diff = std::abs(fg.estimate.drift_b(i) - lin.estimate.drift_b(i));
    EXPECT_LT(diff, 0.2 * lin.estimate.sigma_b(i)) << "axis " << i;
    EXPECT_NEAR(fg.estimate.sigma_b(i) / lin.estimate.sigma_b(i), 1.0, 0.2) << "axis " << i;
  }
  EXPECT_LE(fg.iterations, 5);
  // Nodes once a second, the nine GNSS epochs between them on the preceding node: the same.
  SmootherOptions o1 = FactorGraph(o);
  o1.node_interval_s = 1.0;
  const SmootherRun fg1 = RunSmoother(flight, o1);
  Print("factor graph, a node a second", fg1, sim.drift_b);
  ASSERT_TRUE(fg1.converged);
  EXPECT_EQ(Figure(fg1.estimate, "nodes"), 3601.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(fg1.estimate.drift_b(i) - lin.estimate.drift_b(i)),
              0.2 * lin.estimate.sigma_b(i))
        << "axis " << i;
    EXPECT_NEAR(fg1.estimate.sigma_b(i) / lin.estimate.sigma_b(i), 1.0, 0.2) << "axis " << i;
  }
  // The refinement from the smoothed nodes follows the truth.
  const std::vector<NavState> nav = RefinedTrajectory(flight, fg);
  const test::NavErrors ne = test::MaxNavErrors(nav, sim.truth);
  std::printf("refined: max horizontal %.2f m, attitude %.4f deg\n", ne.max_pos_m,
              units::RadToDeg(ne.max_att_rad));
  EXPECT_LT(ne.max_pos_m, 5.0);
  EXPECT_LT(units::RadToDeg(ne.max_att_rad), 0.05);
}

TEST(FactorGraphSmoother, ConvergesOnAOneDegreePerSecondBias) {
  sim::Scenario sc = test::TwentyMinuteHeli(5.0);
  sc.imu.gyro_drift_deg_per_h = Vec3(0.0, 0.0, 3600.0);
  sc.imu.arw_deg_per_sqrt_h = 0.3;  // a MEMS unit
  sc.imu.vrw_mps_per_sqrt_h = 0.3;
  sc.gnss.sigma_v_mps = 0.1;
  const sim::SimOutput sim = sim::Simulate(sc, {});
  Flight flight = sim::ToFlight(sim);
  // The flight model of a raw, uncalibrated gyro: turn-on biases up to a few thousand deg/h.
  flight.model.drift_sigma_deg_per_h = 3600.0;
  SmootherOptions o = test::SmootherNoiseOf(sc);
  const SmootherRun fg = RunSmoother(flight, FactorGraph(o));
  Print("3600 deg/h, factor graph", fg, sim.drift_b);
  ASSERT_TRUE(fg.converged);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(fg.estimate.drift_b(i) - sim.drift_b(i)), 2.0 * fg.estimate.sigma_b(i))
        << "axis " << i;
  }
}

// The same flight with a flight model that expects a calibrated gyro (10 deg/h): the Kalman
// start is far off, and the graph must either still find the bias or say it did not: never a
// local minimum reported as an estimate.
TEST(FactorGraphSmoother, AFarStartOnAOneDegreePerSecondBiasIsNeverAWrongEstimate) {
  sim::Scenario sc = test::TwentyMinuteHeli(5.0);
  sc.imu.gyro_drift_deg_per_h = Vec3(0.0, 0.0, 3600.0);
  sc.imu.arw_deg_per_sqrt_h = 0.3;
  sc.imu.vrw_mps_per_sqrt_h = 0.3;
  sc.gnss.sigma_v_mps = 0.1;
  const sim::SimOutput sim = sim::Simulate(sc, {});
  Flight flight = sim::ToFlight(sim);
  flight.model.drift_sigma_deg_per_h = 10.0;
  const SmootherRun fg = RunSmoother(flight, FactorGraph(test::SmootherNoiseOf(sc)));
  Print("3600 deg/h from a 10 deg/h flight model, factor graph", fg, sim.drift_b);
  if (fg.converged) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT(std::abs(fg.estimate.drift_b(i) - sim.drift_b(i)), 3.0 * fg.estimate.sigma_b(i))
          << "axis " << i;
    }
  } else {
    EXPECT_FALSE(fg.estimate.drift_b.allFinite());
  }
}

TEST(FactorGraphSmoother, MemsFlightInAtMostFiveIterations) {
  sim::Scenario sc = test::TwentyMinuteHeli(5.0);
  sc.imu.gyro_drift_deg_per_h = Vec3(40.0, -25.0, 15.0);
  sc.imu.arw_deg_per_sqrt_h = 0.3;
  sc.imu.vrw_mps_per_sqrt_h = 0.3;
  sc.gnss.sigma_v_mps = 0.1;
  const sim::SimOutput sim = sim::Simulate(sc, {});
  const SmootherRun fg = RunSmoother(sim::ToFlight(sim), FactorGraph(test::SmootherNoiseOf(sc)));
  Print("MEMS, factor graph", fg, sim.drift_b);
  ASSERT_TRUE(fg.converged);
  EXPECT_LE(fg.iterations, 5);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(fg.estimate.drift_b(i) - sim.drift_b(i)), 2.0 * fg.estimate.sigma_b(i))
        << "axis " << i;
  }
}

// Horizontal accelerometer biases of 300 and -200 micro-g on the 60-minute helicopter flight
// (nodes once a second): the drift-only fit (8 states in the Kalman filter's terms) takes them
// for drift and tilt and is off by 8 of its sigmas on x and z; with accel_bias_states the drifts
// and the biases are found within 2 sigma. (At 50 / -30 micro-g the drift-only fit is still
// within 1.4 sigma on this flight: not a test of anything.)
TEST(FactorGraphSmoother, AccelBiasStatesFindThreeHundredAndMinusTwoHundredMicroG) {
  constexpr double kMicroG = 9.80665e-6;  // m/s^2
  sim::Scenario sc = test::HeliScenario();
  sc.imu.rate_hz = 50;
  const Vec3 accel_bias_b(300.0 * kMicroG, -200.0 * kMicroG, 0.0);
  sc.imu.accel_bias_mps2 = accel_bias_b;
  const sim::SimOutput sim = sim::Simulate(sc, {});
  const Flight flight = sim::ToFlight(sim);
  SmootherOptions o = FactorGraph(test::SmootherNoiseOf(sc));
  o.prior_heading_sigma_deg = 0.5;
  o.node_interval_s = 1.0;
  o.accel_bias_states = false;  // drift only (the accelerometer biases are on by default)
  const SmootherRun biased = RunSmoother(flight, o);
  o.accel_bias_states = true;
  const SmootherRun fit = RunSmoother(flight, o);
  Print("accel biases 300 / -200 micro-g, drift only", biased, sim.drift_b);
  Print("accel biases 300 / -200 micro-g, accel_bias_states", fit, sim.drift_b);
  ASSERT_TRUE(biased.converged);
  ASSERT_TRUE(fit.converged);
  const Vec3 z_biased =
      (biased.estimate.drift_b - sim.drift_b).cwiseQuotient(biased.estimate.sigma_b);
  EXPECT_GT(z_biased.cwiseAbs().maxCoeff(), 5.0);  // visibly off
  for (int i = 0; i < 3; ++i)
    EXPECT_LT(std::abs(fit.estimate.drift_b(i) - sim.drift_b(i)), 2.0 * fit.estimate.sigma_b(i))
        << "axis " << i;
  const Eigen::Vector2d b(Figure(fit.estimate, "accel_bias_x_mps2"),
                          Figure(fit.estimate, "accel_bias_y_mps2"));
  const Eigen::Vector2d sb(Figure(fit.estimate, "accel_bias_x_sigma_mps2"),
                           Figure(fit.estimate, "accel_bias_y_sigma_mps2"));
  std::printf("accel bias [%.1f %.1f] +/- [%.1f %.1f] micro-g (truth [300 -200])\n",
              b.x() / kMicroG, b.y() / kMicroG, sb.x() / kMicroG, sb.y() / kMicroG);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(std::abs(b(i) - accel_bias_b(i)), 2.0 * sb(i)) << "axis " << i;
    EXPECT_LT(sb(i), 10.0 * kMicroG) << "axis " << i;  // determined: 3.3 and 3.6 measured
  }
}

// use_gnss_position: the fixes (1 m, 10 Hz) tie the nodes' horizontal position, which without
// them follows only the integrated velocity from the first node's prior (1.08 m off at worst
// over the hour, against 0.26 m with the fixes). The drifts stay within 2 sigma either way. No
// lever arm: the simulator puts the lever arm into the GNSS height but not into lat/lon.
TEST(FactorGraphSmoother, GnssPositionFactorsTieTheNodesToTheFixes) {
  sim::Scenario sc = test::HeliScenario();
  sc.imu.rate_hz = 50;
  const sim::SimOutput sim = sim::Simulate(sc, {});
  const Flight flight = sim::ToFlight(sim);
  SmootherOptions o = FactorGraph(test::SmootherNoiseOf(sc));
  o.prior_heading_sigma_deg = 0.5;
  o.node_interval_s = 1.0;
  const SmootherRun vel = RunSmoother(flight, o);
  o.use_gnss_position = true;
  const SmootherRun pos = RunSmoother(flight, o);
  Print("velocity and height", vel, sim.drift_b);
  Print("use_gnss_position", pos, sim.drift_b);
  ASSERT_TRUE(vel.converged);
  ASSERT_TRUE(pos.converged);
  auto max_horizontal_m = [&](const SmootherRun& r) {
    double worst = 0.0;
    size_t k = 0;
    for (const NavState& n : r.nodes) {
      while (k + 1 < sim.truth.size() && sim.truth[k].t_ns < n.t_ns) ++k;
      const NavState& t = sim.truth[k];
      const earth::Radii rad = earth::RadiiAt(t.lat_rad);
      const double de = (n.lon_rad - t.lon_rad) * (rad.R_N + t.h_m) * std::cos(t.lat_rad);
      const double dn = (n.lat_rad - t.lat_rad) * (rad.R_M + t.h_m);
      worst = std::max(worst, std::hypot(de, dn));
    }
    return worst;
  };
  const double e_vel = max_horizontal_m(vel), e_pos = max_horizontal_m(pos);
  std::printf("max horizontal node error: velocity only %.2f m, with position %.2f m\n", e_vel,
              e_pos);
  EXPECT_LT(e_pos, 0.5);          // half the fixes' sigma
  EXPECT_GT(e_vel, 2.0 * e_pos);  // the fixes are what ties them
  for (const SmootherRun* r : {&vel, &pos})
    for (int i = 0; i < 3; ++i)
      EXPECT_LT(std::abs(r->estimate.drift_b(i) - sim.drift_b(i)), 2.0 * r->estimate.sigma_b(i))
          << "axis " << i;
}

/// Twenty Monte Carlo runs of the drifts against their covariances: every run converges, the
/// average NEES (3 dof each; the sum ~ chi2(60)) is inside its two-sided 95 % band [40.48,
/// 83.30] / 20 and no axis's mean z is beyond 0.67 (3 sigma of a mean of 20).
class TwentySeedNees {
 public:
  static constexpr int kSeeds = 20;
  void Add(int seed, const SmootherRun& run, const Vec3& truth_b) {
    converged_ += run.converged ? 1 : 0;
    const Vec3 err = run.estimate.drift_b - truth_b;
    const Eigen::Matrix3d P = run.covariance_c.topLeftCorner<3, 3>();
    const double nees = err.dot(P.ldlt().solve(err));
    nees_sum_ += nees;
    mean_z_ += err.cwiseQuotient(P.diagonal().cwiseSqrt()) / kSeeds;
    std::printf(
        "seed %2d: NEES %5.2f, %d it, error [%.4f %.4f %.4f] sigma [%.4f %.4f %.4f] deg/h\n", seed,
        nees, run.iterations, err.x() * kToDegH, err.y() * kToDegH, err.z() * kToDegH,
        std::sqrt(P(0, 0)) * kToDegH, std::sqrt(P(1, 1)) * kToDegH, std::sqrt(P(2, 2)) * kToDegH);
  }
  void Check() const {
    const double anees = nees_sum_ / kSeeds;
    std::printf("average NEES %.3f (95 %% band [%.3f, %.3f]); per-axis mean z [%.2f %.2f %.2f]\n",
                anees, 40.48 / kSeeds, 83.30 / kSeeds, mean_z_.x(), mean_z_.y(), mean_z_.z());
    EXPECT_EQ(converged_, kSeeds);
    EXPECT_GT(anees, 40.48 / kSeeds);
    EXPECT_LT(anees, 83.30 / kSeeds);
    for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(mean_z_(i)), 0.67) << "axis " << i;
  }

 private:
  double nees_sum_ = 0.0;
  Vec3 mean_z_ = Vec3::Zero();
  int converged_ = 0;
};

// The same consistency check as SmootherMonteCarlo.NeesOfTwentySeedsIsInsideTheChiSquareBand
// (smoother_monte_carlo_test.cpp) with the factor graph: 20 seeds of the 20-minute helicopter
// flight, average NEES of the 3 drifts inside the two-sided 95 % chi-square band.
TEST(FactorGraphMonteCarlo, NeesOfTwentySeedsIsInsideTheChiSquareBand) {
  const sim::Scenario sc = test::TwentyMinuteHeli(2);
  const SmootherOptions o = FactorGraph(test::SmootherNoiseOf(sc));
  TwentySeedNees tally;
  for (int seed = 1; seed <= TwentySeedNees::kSeeds; ++seed) {
    const sim::SimOutput sim = sim::Simulate(sc, {static_cast<std::uint64_t>(seed)});
    tally.Add(seed, RunSmoother(sim::ToFlight(sim), o), sim.drift_b);
  }
  tally.Check();
}

// 90 minutes straight and level: the drifts about the level axes are told from the initial tilt
// and heading errors and the accelerometer biases only through the Earth rate and the slow
// Schuler dynamics, so their sigmas are mostly those priors' share. A Monte Carlo whose flights
// all start at the true attitude with zero accelerometer biases never realises that share (its
// NEES was 1.14, below the band, with errors an eighth of the x sigma): each seed here draws the
// initial attitude, velocity and position errors and the horizontal accelerometer biases from
// the priors the smoother is given, as a real flight's would be.
TEST(FactorGraphMonteCarlo, NinetyMinuteStraightNeesOfTwentySeedsIsInsideTheBand) {
  sim::Scenario sc = test::HeliScenario();
  sc.imu.rate_hz = 50;
  sc.gnss.rate_hz = 2;
  sc.profile = test::StraightProfile(5400.0, sc.profile.speed_mps);
  SmootherOptions o = FactorGraph(test::SmootherNoiseOf(sc));
  o.prior_heading_sigma_deg = 0.5;
  TwentySeedNees tally;
  for (int seed = 1; seed <= TwentySeedNees::kSeeds; ++seed) {
    std::mt19937_64 rng(7000 + static_cast<std::uint64_t>(seed));
    std::normal_distribution<double> n(0.0, 1.0);
    sc.imu.accel_bias_mps2 =
        Vec3(o.prior_accel_bias_sigma_mps2 * n(rng), o.prior_accel_bias_sigma_mps2 * n(rng), 0.0);
    const sim::SimOutput sim = sim::Simulate(sc, {static_cast<std::uint64_t>(seed)});
    Flight flight = sim::ToFlight(sim);
    const double tilt = units::DegToRad(o.prior_tilt_sigma_deg);
    const Vec3 att_err(tilt * n(rng), tilt * n(rng),
                       units::DegToRad(o.prior_heading_sigma_deg) * n(rng));
    NavState& x0 = flight.initial;
    x0.q_n_b = (QuatExp(att_err) * x0.q_n_b).normalized();  // navigation-frame rotation
    x0.v_n += o.prior_velocity_sigma_mps * Vec3(n(rng), n(rng), n(rng));
    const earth::Radii r = earth::RadiiAt(x0.lat_rad);
    const double sp = flight.model.position_sigma_m;
    x0.lat_rad += sp * n(rng) / (r.R_M + x0.h_m);
    x0.lon_rad += sp * n(rng) / ((r.R_N + x0.h_m) * std::cos(x0.lat_rad));
    x0.h_m += sp * n(rng);
    tally.Add(seed, RunSmoother(flight, o), sim.drift_b);
  }
  tally.Check();
}

class FactorGraphStraight : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim::Scenario sc = test::HeliScenario();
    sc.imu.rate_hz = 50;
    sc.gnss.rate_hz = 2;
    sc.profile = test::StraightProfile(5400.0, sc.profile.speed_mps);
    sim_ = new sim::SimOutput(sim::Simulate(sc, {}));
    const Flight flight = sim::ToFlight(*sim_);
    SmootherOptions o = test::SmootherNoiseOf(sc);
    o.prior_heading_sigma_deg = 0.5;
    with_ = new SmootherRun(RunSmoother(flight, FactorGraph(o)));
    linear_ = new SmootherRun(RunSmoother(flight, o));
    o.prior_heading_sigma_deg = 180.0;
    without_ = new SmootherRun(RunSmoother(flight, FactorGraph(o)));
    Print("90 min straight, heading prior 0.5 deg, factor graph", *with_, sim_->drift_b);
    Print("90 min straight, heading prior 0.5 deg, linear", *linear_, sim_->drift_b);
    Print("90 min straight, no heading prior, factor graph", *without_, sim_->drift_b);
  }
  static void TearDownTestSuite() {
    delete sim_;
    delete with_;
    delete linear_;
    delete without_;
  }
  static sim::SimOutput* sim_;
  static SmootherRun *with_, *linear_, *without_;
};
sim::SimOutput* FactorGraphStraight::sim_ = nullptr;
SmootherRun* FactorGraphStraight::with_ = nullptr;
SmootherRun* FactorGraphStraight::linear_ = nullptr;
SmootherRun* FactorGraphStraight::without_ = nullptr;

// One test: the fixture's three solves of 90 minutes run once.
TEST_F(FactorGraphStraight, ConvergesWithAndWithoutAHeadingPriorAndNamesTheOpenDirection) {
  ASSERT_TRUE(with_->converged);
  const DriftEstimate& e = with_->estimate;
  for (int i = 0; i < 3; ++i)
    EXPECT_LT(std::abs(e.drift_b(i) - sim_->drift_b(i)), 3.0 * e.sigma_b(i)) << "axis " << i;
  std::printf("sigma factor graph / linear: x %.2f y %.2f z %.2f\n",
              e.sigma_b.x() / linear_->estimate.sigma_b.x(),
              e.sigma_b.y() / linear_->estimate.sigma_b.y(),
              e.sigma_b.z() / linear_->estimate.sigma_b.z());
  // The same model as the linear formulation: the same sigmas (the RTS cross-check's).
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(e.sigma_b(i) / linear_->estimate.sigma_b(i), 1.0, 0.3) << "axis " << i;

  // The iteration ends (no stall at max_iterations), and the report says what is left open.
  EXPECT_LT(Figure(without_->estimate, "preintegration_passes"), 10.0);
  const DriftObservability& obs = without_->observability;
  std::printf("%s", without_->estimate.summary.c_str());
  EXPECT_NE(obs.directions[2].status, DriftDirection::Status::kWell);
  EXPECT_NE(without_->estimate.summary.find("Weakest direction"), std::string::npos);
}

}  // namespace
}  // namespace driftlab::solvers
