// The restored raw Thor log (issue 13): the forward gyro's bias is about -4140 deg/h (the
// stationary frames before the EKF starts and after landing). Each method finds it, or says it
// cannot; none reports a diverged number.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "driftlab/core/units.h"
#include "driftlab/estimators/kalman_estimator.h"
#include "driftlab/estimators/static_estimator.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/solvers/smoother_estimator.h"
#include "test_util.h"

namespace driftlab {
namespace {

constexpr double kForwardBiasDegH = -4140.0;  // body y (nose) in RFU

double DegH(double x) { return x * units::kRadPerSecToDegPerHour; }

TEST(ThorRaw, KalmanFindsTheForwardBiasWithASigmaThatCoversItsError) {
  const io::FlightSetup s = io::LoadFlightSetup(test::SourcePath("configs/umn_thor_flight75.yaml"));
  const DriftEstimate k = KalmanEstimator(s.kalman, false).Run(s.flight);
  const double y = DegH(k.drift_b.y()), sy = DegH(k.sigma_b.y());
  std::printf("kalman forward %.1f +/- %.1f deg/h\n", y, sy);
  EXPECT_NEAR(y, kForwardBiasDegH, 50.0);
  // The reference itself is known to about 25 deg/h (README of the dataset).
  EXPECT_LT(std::abs(y - kForwardBiasDegH), 3.0 * std::hypot(sy, 25.0));
}

TEST(ThorRaw, StaticAfterLandingFindsItAndTheMotorRunningSegmentsAreFlagged) {
  const io::FlightSetup s = io::LoadFlightSetup(test::SourcePath("configs/umn_thor_flight75.yaml"));
  const DriftEstimate e = StaticEstimator().Run(s.flight);
  double last_y = kNaN, last_sy = kNaN, segments = 0;
  for (const auto& [key, value] : e.diagnostics.figures) {
    if (key == "segments") segments = value;
  }
  ASSERT_GE(segments, 2);
  const std::string p = "segment_" + std::to_string(static_cast<int>(segments)) + "_";
  for (const auto& [key, value] : e.diagnostics.figures) {
    if (key == p + "drift_y_deg_per_h") last_y = value;
    if (key == p + "sigma_y_deg_per_h") last_sy = value;
  }
  std::printf("static after landing %.1f +/- %.1f, combined %.1f +/- %.1f deg/h\n", last_y, last_sy,
              DegH(e.drift_b.y()), DegH(e.sigma_b.y()));
  EXPECT_NEAR(last_y, kForwardBiasDegH, 50.0);
  EXPECT_LT(std::abs(last_y - kForwardBiasDegH), 2.0 * last_sy + 25.0);
  // With the motor running on the ground the gyro reads 80-140 deg/h more: the segments disagree,
  // and the combined sigma carries it.
  bool flagged = false;
  for (const std::string& n : e.diagnostics.notes)
    flagged |= n.find("warning: axis y: the stationary segments disagree") != std::string::npos;
  EXPECT_TRUE(flagged);
  EXPECT_LT(std::abs(DegH(e.drift_b.y()) - kForwardBiasDegH), 2.0 * DegH(e.sigma_b.y()));
}

// The forward gyro's bias is not one number on this flight: at rest it reads -4126 after landing
// (motor off, with -4134 before the onboard EKF starts, the reference above) but -4219 to -4280
// in the three ground segments before take-off (motor running). The factor graph fits one
// constant drift to the whole flight, most of it airborne, and finds it near -4195 whatever the
// declared noise (ARW 1.0-3.0: -4192 to -4198). So it must converge (issue 15), land inside the
// span of the values the gyro reads at rest on this flight, and say that the drift moves; the
// -4140 +/- 50 of issue 13 is the motor-off value, 52 deg/h from the whole-flight one.
TEST(ThorRaw, TheSmootherConvergesInsideTheSpanOfTheGroundSegments) {
  const io::FlightSetup s = io::LoadFlightSetup(test::SourcePath("configs/umn_thor_flight75.yaml"));
  const DriftEstimate e = solvers::SmootherEstimator(s.smoother).Run(s.flight);
  const double y = DegH(e.drift_b.y()), sy = DegH(e.sigma_b.y());
  std::printf("smoother forward %.1f +/- %.1f deg/h\n", y, sy);
  ASSERT_TRUE(std::isfinite(y)) << e.summary;
  ASSERT_TRUE(std::isfinite(sy));
  double lo = 1e9, hi = -1e9;
  for (const StaticSegmentEstimate& g : EstimateStaticSegments(s.flight)) {
    lo = std::min(lo, DegH(g.drift_b.y()) - 2.0 * DegH(g.sigma_b.y()));
    hi = std::max(hi, DegH(g.drift_b.y()) + 2.0 * DegH(g.sigma_b.y()));
  }
  ASSERT_LT(lo, hi);
  EXPECT_GT(y, lo);
  EXPECT_LT(y, hi);
  // The halves of the flight say the same as the ground segments: the drift moves, by about 160
  // deg/h from the first half to the second on the forward gyro. The check says so, and the
  // sigma carries it, so that it covers the distance to the motor-off reference.
  bool flagged = false;
  for (const std::string& n : e.diagnostics.notes)
    flagged |=
        n.find("warning: axis y: the two halves of the flight disagree") != std::string::npos;
  EXPECT_TRUE(flagged) << e.summary;
  EXPECT_LT(std::abs(y - kForwardBiasDegH), 2.0 * sy);
  // Not a diverged or a prior-held number: 30x tighter than the 3000 deg/h prior.
  EXPECT_LT(sy, 100.0);
}

}  // namespace
}  // namespace driftlab
