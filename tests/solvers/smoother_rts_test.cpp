// The key cross-check (issue 7): on the same LinearizedFlight, with the same prior, Q and R and
// no robust loss, the batch smoother (Ceres, SPARSE_NORMAL_CHOLESKY) and the Kalman filter's RTS
// pass (estimators/linear_kalman.h, written independently) solve the same linear-Gaussian
// problem, so their drift, drift covariance and smoothed states along the flight must agree.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "driftlab/core/units.h"
#include "driftlab/estimators/linear_kalman.h"
#include "driftlab/sim/simulator.h"
#include "driftlab/solvers/batch_smoother.h"
#include "driftlab/solvers/smoother_estimator.h"
#include "test_util.h"

namespace driftlab::solvers {
namespace {

struct Case {
  Flight flight;
  LinearizedFlight lin;
  SmootherOptions options;
  SmootherPrior prior;
};

// 13 minutes of the helicopter flight (two turns), linearised about the raw gyros: the drift to
// find is the full [2, -1.5, 1] deg/h, with a GNSS outage for prediction-only epochs.
Case MakeCase(bool accel_bias_states) {
  sim::Scenario sc = test::HeliScenario();
  sc.profile.segments.resize(4);
  sc.imu.rate_hz = 50;
  sc.gnss.outages = {{400.0, 30.0}};
  Case c;
  c.flight = sim::ToFlight(sim::Simulate(sc, {}));
  c.options.robust_loss = SmootherRobustLoss::kNone;
  c.options.accel_bias_states = accel_bias_states;
  c.options.arw_deg_per_sqrt_h = sc.imu.arw_deg_per_sqrt_h;
  c.options.vrw_mps_per_sqrt_h = sc.imu.vrw_mps_per_sqrt_h;
  c.options.prior_drift_sigma_deg_per_h = 10.0;  // the RTS needs a finite P0 on every state
  c.options.prior_accel_bias_sigma_mps2 = 0.01;
  LinearizeOptions lo;
  lo.model = c.options.ErrorModel();
  lo.initial = c.flight.initial;
  c.lin = Linearize(c.flight, lo);
  c.prior = MakePrior(c.options);
  return c;
}

ErrMat PriorCovariance(const SmootherPrior& p) {
  const int n = static_cast<int>(p.sigma.size());
  ErrMat P0 = ErrMat::Zero(n, n);
  for (int i = 0; i < n; ++i) P0(i, i) = p.sigma(i) * p.sigma(i);
  return P0;
}

void ExpectSmootherEqualsRts(const Case& c) {
  const int n = c.lin.num_states();
  BatchSmoother bs(c.lin, c.prior, c.options);
  bs.Solve();
  const ConstantCovariance cov = bs.Covariance();
  ASSERT_TRUE(cov.ok) << cov.message;

  LinearKalmanOptions ko;
  ko.smooth = true;
  const LinearKalmanResult rts = RunLinearKalman(c.lin, c.prior.mean, PriorCovariance(c.prior), ko);
  ASSERT_EQ(rts.x_smooth.size(), c.lin.epochs.size());

  // The constant block: estimate and covariance.
  const Eigen::VectorXd c_batch = bs.Constants();
  const Eigen::VectorXd c_rts = rts.x_smooth.front().tail(n - 5);
  const double rel_c = (c_batch - c_rts).norm() / c_rts.norm();
  const Eigen::MatrixXd P_rts = rts.P_smooth.front().bottomRightCorner(n - 5, n - 5);
  double rel_P = 0.0;
  for (int i = 0; i < n - 5; ++i)
    for (int j = 0; j < n - 5; ++j)
      rel_P = std::max(rel_P,
                       std::abs(cov.cc(i, j) - P_rts(i, j)) / std::sqrt(P_rts(i, i) * P_rts(j, j)));
  const Vec3 d = c_rts.head<3>() * units::kRadPerSecToDegPerHour;
  std::printf("drift (RTS) [%.6f %.6f %.6f] deg/h, sigma [%.5f %.5f %.5f]\n", d.x(), d.y(), d.z(),
              std::sqrt(P_rts(0, 0)) * units::kRadPerSecToDegPerHour,
              std::sqrt(P_rts(1, 1)) * units::kRadPerSecToDegPerHour,
              std::sqrt(P_rts(2, 2)) * units::kRadPerSecToDegPerHour);
  std::printf("smoother vs RTS: constants rel %.2e, covariance rel %.2e\n", rel_c, rel_P);
  EXPECT_LT(rel_c, 1e-6);
  EXPECT_LT(rel_P, 1e-6);

  // The smoothed error states along the flight, per component against its range.
  Eigen::Matrix<double, 5, 1> max_abs = Eigen::Matrix<double, 5, 1>::Zero(), max_diff = max_abs;
  for (size_t k = 0; k < c.lin.epochs.size(); ++k) {
    const Eigen::Matrix<double, 5, 1> xr = rts.x_smooth[k].head<5>();
    max_abs = max_abs.cwiseMax(xr.cwiseAbs());
    max_diff = max_diff.cwiseMax((bs.States()[k].head<5>() - xr).cwiseAbs());
  }
  const Eigen::Matrix<double, 5, 1> rel_x = max_diff.cwiseQuotient(max_abs);
  std::printf(
      "states along %zu epochs, max |diff| / max |x|: dVE %.1e dVN %.1e PhiE %.1e "
      "PhiN %.1e PhiU %.1e\n",
      c.lin.epochs.size(), rel_x(0), rel_x(1), rel_x(2), rel_x(3), rel_x(4));
  EXPECT_LT(rel_x.maxCoeff(), 1e-6);

  // The covariance of the block elimination (an independent route) agrees with ceres::Covariance.
  const Eigen::MatrixXd M = bs.MarginalInformation();
  const Eigen::MatrixXd cov_elim = M.inverse();
  const Eigen::MatrixXd cc_elim = cov_elim.bottomRightCorner(n - 5, n - 5);
  const Eigen::MatrixXd e0_elim = cov_elim.topLeftCorner(5, 5);
  EXPECT_LT((cc_elim - cov.cc).norm() / cov.cc.norm(), 1e-6);
  EXPECT_LT((e0_elim - cov.e0).norm() / cov.e0.norm(), 1e-6);
}

TEST(SmootherVsRts, DriftCovarianceAndStatesAgreeOnTheLinearModel) {
  const Case c = MakeCase(false);
  ExpectSmootherEqualsRts(c);
}

TEST(SmootherVsRts, AgreeWithAccelerometerBiasStates) {
  const Case c = MakeCase(true);
  ExpectSmootherEqualsRts(c);
}

}  // namespace
}  // namespace driftlab::solvers
