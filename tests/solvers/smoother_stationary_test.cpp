// The factor graph on a flight with two minutes at rest before take-off and after landing
// (issue 13): with the stationary segments (zero velocity at the nodes at rest and each segment's
// static drift along the body vertical, as the Kalman filter has them) its drift sigmas are
// smaller than without, and both estimates are within their sigmas of the truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "driftlab/core/units.h"
#include "driftlab/sim/simulator.h"
#include "driftlab/solvers/smoother_estimator.h"
#include "test_util.h"

namespace driftlab::solvers {
namespace {

const Vec3 kDriftDegH(40.0, -25.0, 15.0);
constexpr double kArwDegPerSqrtH = 0.3;

double Figure(const DriftEstimate& e, const std::string& key) {
  for (const auto& [k, v] : e.diagnostics.figures)
    if (k == key) return v;
  return kNaN;
}

TEST(SmootherStationary, TheRestsMakeTheFactorGraphSigmasSmaller) {
  const sim::Scenario sc = test::GroundAndFlightScenario(120.0, kDriftDegH, kArwDegPerSqrtH);
  Flight with = sim::ToFlight(sim::Simulate(sc, {2}));
  with.model.heading_sigma_deg = 1.0;
  with.model.attitude_sigma_deg = 0.5;
  Flight without = with;
  without.stationary.zupt = false;
  SmootherOptions o = test::SmootherNoiseOf(sc);
  o.formulation = SmootherFormulation::kFactorGraph;
  o.prior_heading_sigma_deg = 1.0;
  o.prior_tilt_sigma_deg = 0.5;
  o.prior_drift_sigma_deg_per_h = 200.0;
  const SmootherRun rw = RunSmoother(with, o);
  const SmootherRun ro = RunSmoother(without, o);
  ASSERT_TRUE(rw.converged);
  ASSERT_TRUE(ro.converged);
  constexpr double k = units::kRadPerSecToDegPerHour;
  const Vec3 ew = rw.estimate.drift_b * k - kDriftDegH, sw = rw.estimate.sigma_b * k;
  const Vec3 eo = ro.estimate.drift_b * k - kDriftDegH, so = ro.estimate.sigma_b * k;
  std::printf("factor graph with the rests: error [%.3f %.3f %.3f] sigma [%.3f %.3f %.3f] deg/h\n",
              ew.x(), ew.y(), ew.z(), sw.x(), sw.y(), sw.z());
  std::printf("factor graph without:        error [%.3f %.3f %.3f] sigma [%.3f %.3f %.3f] deg/h\n",
              eo.x(), eo.y(), eo.z(), so.x(), so.y(), so.z());
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(sw(i), so(i)) << "axis " << i;
    EXPECT_LT(std::abs(ew(i)), 3.0 * sw(i)) << "axis " << i;
    EXPECT_LT(std::abs(eo(i)), 3.0 * so(i)) << "axis " << i;
  }
  // About one zero-velocity factor a second over the two rests (less the detector's margins),
  // and one vertical-drift factor per rest; none without.
  EXPECT_EQ(Figure(rw.estimate, "stationary_segments"), 2.0);
  EXPECT_GT(Figure(rw.estimate, "zupt_factors"), 200.0);
  EXPECT_LE(Figure(rw.estimate, "zupt_factors"), 242.0);
  EXPECT_EQ(Figure(rw.estimate, "vertical_drift_factors"), 2.0);
  EXPECT_EQ(Figure(ro.estimate, "zupt_factors"), 0.0);
}

}  // namespace
}  // namespace driftlab::solvers
