// The smoother and the RTS pass on the same flight model (issue 12): with the same noise and the
// same priors (initial.heading_sigma_deg 0.5 and the rest), the two are the same estimator on
// the linear model, so their drift sigmas agree; before the flight model they differed only
// because each method had its own priors (0.44 / 0.37 / 0.13 against 0.064 / 0.051 / 0.065
// deg/h on this flight). Both are checked against an independent, analytic reference: on a
// straight flight a heading error Phi_U acts on the level channels like a drift (east: Omega_N
// Phi_U, north: the transport rate v/R times Phi_U), so the horizontal drifts are known only as
// well as the heading prior allows, plus the gyro noise floor ARW/sqrt(T)
// (docs/math/smoother.md, "independent reference").
#include <gtest/gtest.h>

#include "driftlab/core/earth.h"
#include "driftlab/core/units.h"
#include "driftlab/estimators/kalman_estimator.h"
#include "driftlab/io/method_options.h"
#include "driftlab/sim/simulator.h"
#include "driftlab/solvers/smoother_estimator.h"
#include "test_util.h"

namespace driftlab {
namespace {

// The reference sigma of the horizontal drifts (deg/h, body x, y) on a straight flight: the
// heading error's equivalent drift, rotated into body axes, with the noise floor.
Eigen::Vector2d HeadingLimitedDriftSigmaDegPerH(const Flight& f, double heading_sigma_deg) {
  const NavState& x = f.initial;
  // The navigation frame's rate w_in = Earth rate + transport rate (E, N, U): a heading error
  // Phi_U turns the level frame like the drifts (E, N) = (w_N, -w_E) Phi_U would.
  const Vec3 w_in_n = earth::EarthRateN(x.lat_rad) + earth::TransportRateN(x.v_n, x.lat_rad, x.h_m);
  const Eigen::Vector2d per_rad(w_in_n.y(), -w_in_n.x());
  const double phi = heading_sigma_deg * units::kDegToRad;
  const double floor =
      units::DegPerHourToRadPerSec(f.model.arw_deg_per_sqrt_h / std::sqrt(f.DurationS() / 3600.0));
  const Mat3 C_b_n = x.C_n_b().transpose();
  Eigen::Vector2d out;
  for (int i = 0; i < 2; ++i) {
    const double heading_part = std::abs(C_b_n.row(i).head<2>().dot(per_rad)) * phi;
    out(i) = std::hypot(heading_part, floor) * units::kRadPerSecToDegPerHour;
  }
  return out;
}

TEST(SmootherFlightModel, NinetyMinuteStraightFlightHasTheRtsSigmasWithTheSamePriors) {
  sim::Scenario sc = test::HeliScenario();
  sc.imu.rate_hz = 50;
  sc.gnss.rate_hz = 5;
  sc.profile = test::StraightProfile(5400.0, 50.0);
  Flight f = sim::ToFlight(sim::Simulate(sc, {11}));
  f.model.heading_sigma_deg = 0.5;  // initial.heading_sigma_deg: 0.5
  const double k = units::kRadPerSecToDegPerHour;
  const Vec3 truth = f.truth_drift_b.value() * k;
  const Eigen::Vector2d s_ref = HeadingLimitedDriftSigmaDegPerH(f, 0.5);
  std::printf("90 min straight: the independent reference sigma x %.4f y %.4f deg/h\n", s_ref.x(),
              s_ref.y());
  for (const bool accel_bias_states : {true, false}) {
    SCOPED_TRACE(accel_bias_states ? "10 states (the default)" : "8 states");
    KalmanOptions ko = io::KalmanOptionsFor(f.model);
    SmootherOptions so = io::SmootherOptionsFor(f.model);
    ASSERT_DOUBLE_EQ(ko.heading_sigma_deg, so.prior_heading_sigma_deg);
    ASSERT_DOUBLE_EQ(ko.drift_sigma_deg_per_h, so.prior_drift_sigma_deg_per_h);
    ASSERT_TRUE(ko.accel_bias_states && so.accel_bias_states);  // the defaults
    ko.accel_bias_states = so.accel_bias_states = accel_bias_states;
    const DriftEstimate rts = KalmanEstimator(ko, /*smooth=*/true).Run(f);
    const solvers::SmootherRun sm = solvers::RunSmoother(f, so);
    ASSERT_TRUE(sm.converged);
    const Vec3 s_rts = rts.sigma_b * k, s_sm = sm.estimate.sigma_b * k;
    const Vec3 e_rts = rts.drift_b * k - truth, e_sm = sm.estimate.drift_b * k - truth;
    std::printf(
        "%d states: RTS sigma [%.4f %.4f %.4f] error [%.4f %.4f %.4f]; smoother sigma [%.4f "
        "%.4f %.4f] error [%.4f %.4f %.4f] deg/h\n",
        accel_bias_states ? 10 : 8, s_rts.x(), s_rts.y(), s_rts.z(), e_rts.x(), e_rts.y(),
        e_rts.z(), s_sm.x(), s_sm.y(), s_sm.z(), e_sm.x(), e_sm.y(), e_sm.z());
    for (int i = 0; i < 3; ++i) {
      SCOPED_TRACE("axis " + std::to_string(i));
      EXPECT_LT(std::abs(e_sm(i)), 3.0 * s_sm(i));
      EXPECT_LT(std::abs(e_rts(i)), 3.0 * s_rts(i));
      // The same estimator on the same linear model: the 8-state sigmas agree to 5 %. With the
      // accelerometer biases the y sigma depends on the trajectory the model is linearised
      // along (the closed loop's, the smoother's corrected run): 0.0173 against 0.0188 deg/h
      // (docs/math/smoother.md), so there only the reference below applies.
      if (!accel_bias_states) {
        EXPECT_NEAR(s_sm(i) / s_rts(i), 1.0, 0.05);
      }
    }
    for (int i = 0; i < 2; ++i) {
      SCOPED_TRACE("axis " + std::to_string(i));
      EXPECT_GT(s_rts(i) / s_ref(i), 1.0 / 1.3);
      EXPECT_LT(s_rts(i) / s_ref(i), 1.3);
      EXPECT_GT(s_sm(i) / s_ref(i), 1.0 / 1.3);
      EXPECT_LT(s_sm(i) / s_ref(i), 1.3);
    }
  }
}

}  // namespace
}  // namespace driftlab
