// Rank deficiency is detected and reported, not hidden by a prior. Stationary at 55.75 N a
// heading error PhiUP with an east drift of -Omega cos(lat) PhiUP is an exact equilibrium of the
// error model: no velocity error ever. So without a heading prior the east (body x) drift is
// not determined; the report says so, and with a heading prior it says the prior holds it.
#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "driftlab/core/earth.h"
#include "driftlab/core/units.h"
#include "driftlab/sim/simulator.h"
#include "driftlab/solvers/batch_smoother.h"
#include "driftlab/solvers/smoother_estimator.h"
#include "test_util.h"

namespace driftlab::solvers {
namespace {

constexpr double kToDegH = units::kRadPerSecToDegPerHour;

// The exact linear model of a stationary INS heading north: constant A, GNSS noise only.
LinearizedFlight StationaryLinearModel(int epochs) {
  ErrorModelOptions m;
  m.arw_rad_per_sqrt_s = 0.005 * units::kDegPerSqrtHourToRadPerSqrtSec;
  m.vrw_mps_per_sqrt_s = 0.01 * units::kMpsPerSqrtHourToMpsPerSqrtSec;
  LinearizationPoint p;
  p.lat_rad = units::DegToRad(55.75);
  p.h_m = 600.0;
  p.gravity_mps2 = earth::NormalGravity(p.lat_rad, p.h_m);
  p.f_n = Vec3(0.0, 0.0, p.gravity_mps2);
  ErrMat F, Qc, A, Qd;
  ContinuousModel(m, p, &F, &Qc);
  Discretize(F, Qc, 0.5, &A, &Qd);
  LinearizedFlight lin;
  lin.model = m;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n01;
  for (int k = 0; k < epochs; ++k) {
    LinearizedEpoch e;
    e.t_ns = (k + 1) * 500000000LL;
    e.has_measurement = true;
    e.z = 0.05 * Eigen::Vector2d(n01(rng), n01(rng));
    e.R = Eigen::Matrix2d::Identity() * 0.05 * 0.05;
    lin.Push(e, A, Qd);
  }
  return lin;
}

TEST(SmootherObservability, ExactNullDirectionIsRankDeficient) {
  const LinearizedFlight lin = StationaryLinearModel(2400);  // 20 minutes at 2 Hz
  SmootherOptions o;
  o.accel_bias_states = false;  // the 8-state linear model built above
  o.robust_loss = SmootherRobustLoss::kNone;
  o.prior_heading_sigma_deg = 0.0;  // no prior on the heading
  BatchSmoother bs(lin, MakePrior(o), o);
  bs.Solve();
  const ConstantCovariance cov = bs.Covariance();
  EXPECT_FALSE(cov.ok);  // ceres::Covariance sees the rank deficiency
  const Eigen::MatrixXd M = bs.MarginalInformation();
  const Eigen::Matrix3d info =
      M.bottomRightCorner<3, 3>() -
      M.bottomLeftCorner<3, 5>() * M.topLeftCorner<5, 5>().ldlt().solve(M.topRightCorner<5, 3>());
  const DriftObservability obs =
      AnalyseDriftObservability(info, Eigen::Matrix3d::Zero(), FlightExcitation{});
  EXPECT_TRUE(obs.rank_deficient);
  EXPECT_TRUE(obs.directions[2].numerically_singular);
  EXPECT_GT(std::abs(obs.directions[2].axis_b.x()), 0.999);  // body x = east
  bool named = false;
  for (const std::string& l : obs.lines)
    named |= l.find("RANK DEFICIENT: body x (right)") != std::string::npos;
  EXPECT_TRUE(named);

  // With a 1 deg heading prior the same direction is determined by that prior:
  // sigma = Omega cos(lat) * 1 deg.
  o.prior_heading_sigma_deg = 1.0;
  BatchSmoother bs1(lin, MakePrior(o), o);
  bs1.Solve();
  const ConstantCovariance cov1 = bs1.Covariance();
  ASSERT_TRUE(cov1.ok);
  const double expected = earth::kOmegaIe * std::cos(units::DegToRad(55.75)) * units::DegToRad(1.0);
  EXPECT_NEAR(std::sqrt(cov1.cc(0, 0)) / expected, 1.0, 0.02);
}

// The simulated stationary flight: sensor noise breaks the equilibrium only at the noise level,
// so the east drift is reported as not determined (practically rank deficient) instead of being
// given a sigma from the prior; with a heading prior it is weak but determined.
// That the undetermined direction is body x is a statement about the linear error model about
// the initial heading, so it is checked on formulation: linear. The factor graph (the default)
// carries the heading itself: with no heading information at all the heading and the
// horizontal drift trade along a whole circle (drift = measured rate - Earth rate at any
// heading), the solve ends somewhere on it (62.7 deg from the start here) and its undetermined
// direction is the east of that heading in the body frame, which it must report.
TEST(SmootherObservability, StationaryFlightWithoutHeadingPriorIsReported) {
  sim::Scenario sc = test::HeliScenario();
  sc.profile = test::StraightProfile(1200.0, 0.0);
  sc.imu.rate_hz = 50;
  sc.gnss.rate_hz = 2;
  const sim::SimOutput sim = sim::Simulate(sc, {});
  // What GNSS velocity alone determines: without the rest's own information (zero velocity and
  // the static drift along the vertical, which determine z; below, and
  // smoother_stationary_test.cpp).
  const Flight rest = sim::ToFlight(sim);
  Flight flight = rest;
  flight.stationary.zupt = false;
  SmootherOptions o = test::SmootherNoiseOf(sc);
  o.prior_heading_sigma_deg = 0.0;
  SmootherOptions linear = o;
  linear.formulation = SmootherFormulation::kLinear;
  const SmootherRun none_linear = RunSmoother(flight, linear);
  const SmootherRun none = RunSmoother(flight, o);
  o.prior_heading_sigma_deg = 5.0;
  const SmootherRun with = RunSmoother(flight, o);
  for (const SmootherRun* r : {&none_linear, &none, &with}) {
    const DriftObservability& obs = r->observability;
    std::printf(
        "heading prior %s: sigma [%.4f %.4f %.4f] deg/h, weakest %s at %.3f deg/h (%.0f x "
        "best)%s\n",
        r == &none_linear ? "none (linear)"
        : r == &none      ? "none"
                          : "5 deg",
        r->estimate.sigma_b.x() * kToDegH, r->estimate.sigma_b.y() * kToDegH,
        r->estimate.sigma_b.z() * kToDegH, DescribeBodyDirection(obs.directions[2].axis_b).c_str(),
        obs.directions[2].sigma_radps * kToDegH,
        obs.directions[2].sigma_radps / obs.directions[0].sigma_radps,
        r->converged ? "" : ", not converged");
  }
  for (const SmootherRun* r : {&none_linear, &none}) {
    EXPECT_TRUE(r->observability.rank_deficient);
    EXPECT_EQ(r->observability.directions[2].status, DriftDirection::Status::kUndetermined);
    EXPECT_NE(r->estimate.summary.find("RANK DEFICIENT: "), std::string::npos)
        << r->estimate.summary;
  }
  EXPECT_GT(std::abs(none_linear.observability.directions[2].axis_b.x()), 0.9);
  // The factor graph's undetermined direction is horizontal (the heading-drift circle).
  EXPECT_LT(std::abs(none.observability.directions[2].axis_b.z()), 0.1);
  EXPECT_FALSE(with.observability.rank_deficient);
  EXPECT_TRUE(with.converged);
  // Stationary, x (east) rests on the heading prior and z is not excited: both weak, y good.
  for (int i = 1; i < 3; ++i) {
    EXPECT_EQ(with.observability.directions[i].status, DriftDirection::Status::kWeak);
    EXPECT_LT(std::abs(with.observability.directions[i].axis_b.y()), 0.2);
  }
  EXPECT_NE(with.estimate.summary.find("Without turns a heading error"), std::string::npos);
  // The along-track (north, body y) drift is well determined either way.
  EXPECT_LT(with.estimate.sigma_b.y() * kToDegH, 0.05);
  EXPECT_LT(std::abs(with.drift_b.y() - sim.drift_b.y()), 3.0 * with.estimate.sigma_b.y());

  // With the rest: the vertical drift is the static one, to ARW / sqrt(T) over the 20 minutes.
  const SmootherRun at_rest = RunSmoother(rest, o);
  ASSERT_TRUE(at_rest.converged);
  const double floor_deg_h = sc.imu.arw_deg_per_sqrt_h / std::sqrt(1200.0 / 3600.0);
  std::printf("at rest, with the rest's factors: sigma z %.4f deg/h (ARW / sqrt(T) %.4f)\n",
              at_rest.estimate.sigma_b.z() * kToDegH, floor_deg_h);
  EXPECT_NEAR(at_rest.estimate.sigma_b.z() * kToDegH / floor_deg_h, 1.0, 0.1);
  EXPECT_LT(std::abs(at_rest.drift_b.z() - sim.drift_b.z()), 3.0 * at_rest.estimate.sigma_b.z());
  EXPECT_LT(at_rest.estimate.sigma_b.z(), 0.1 * with.estimate.sigma_b.z());
}

}  // namespace
}  // namespace driftlab::solvers
