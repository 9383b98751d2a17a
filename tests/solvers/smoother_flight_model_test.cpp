// The smoother and the RTS pass on the same flight model (issue 12): with the same noise and the
// same priors (initial.heading_sigma_deg 0.5 and the rest), the two are the same estimator on
// the linear model, so their drift sigmas agree; before the flight model they differed only
// because each method had its own priors (0.44 / 0.37 / 0.13 against 0.064 / 0.051 / 0.065
// deg/h on this flight).
#include <gtest/gtest.h>

#include "driftlab/core/units.h"
#include "driftlab/estimators/kalman_estimator.h"
#include "driftlab/io/method_options.h"
#include "driftlab/sim/simulator.h"
#include "driftlab/solvers/smoother_estimator.h"
#include "test_util.h"

namespace driftlab {
namespace {

TEST(SmootherFlightModel, NinetyMinuteStraightFlightHasTheRtsSigmasWithTheSamePriors) {
  sim::Scenario sc = test::HeliScenario();
  sc.imu.rate_hz = 50;
  sc.gnss.rate_hz = 5;
  sc.profile = test::StraightProfile(5400.0, 50.0);
  Flight f = sim::ToFlight(sim::Simulate(sc, {11}));
  f.model.heading_sigma_deg = 0.5;  // initial.heading_sigma_deg: 0.5
  const KalmanOptions ko = io::KalmanOptionsFor(f.model);
  const SmootherOptions so = io::SmootherOptionsFor(f.model);
  ASSERT_DOUBLE_EQ(ko.heading_sigma_deg, so.prior_heading_sigma_deg);
  ASSERT_DOUBLE_EQ(ko.drift_sigma_deg_per_h, so.prior_drift_sigma_deg_per_h);
  const DriftEstimate rts = KalmanEstimator(ko, /*smooth=*/true).Run(f);
  const solvers::SmootherRun sm = solvers::RunSmoother(f, so);
  ASSERT_TRUE(sm.converged);
  const double k = units::kRadPerSecToDegPerHour;
  const Vec3 s_rts = rts.sigma_b * k, s_sm = sm.estimate.sigma_b * k;
  const Vec3 truth = f.truth_drift_b.value() * k;
  const Vec3 e_rts = rts.drift_b * k - truth, e_sm = sm.estimate.drift_b * k - truth;
  std::printf(
      "90 min straight, heading prior 0.5 deg: RTS sigma [%.4f %.4f %.4f] error [%.4f %.4f "
      "%.4f]; smoother sigma [%.4f %.4f %.4f] error [%.4f %.4f %.4f] deg/h\n",
      s_rts.x(), s_rts.y(), s_rts.z(), e_rts.x(), e_rts.y(), e_rts.z(), s_sm.x(), s_sm.y(),
      s_sm.z(), e_sm.x(), e_sm.y(), e_sm.z());
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE("axis " + std::to_string(i));
    EXPECT_NEAR(s_sm(i) / s_rts(i), 1.0, 0.05);
    EXPECT_LT(std::abs(e_sm(i)), 3.0 * s_sm(i));
    EXPECT_LT(std::abs(e_rts(i)), 3.0 * s_rts(i));
  }
}

}  // namespace
}  // namespace driftlab
