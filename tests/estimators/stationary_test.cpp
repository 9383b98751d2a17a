// Stationary segments on a simulated flight with two minutes at rest before take-off and after
// landing: the detector finds exactly those, the static method matches the truth within its
// sigma, and the Kalman filter's zero-velocity updates make its drift sigmas smaller.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "driftlab/core/units.h"
#include "driftlab/estimators/kalman_estimator.h"
#include "driftlab/estimators/static_estimator.h"
#include "driftlab/ins/stationary_detector.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

constexpr double kRestS = 120.0;
constexpr double kArwDegPerSqrtH = 0.3;
const Vec3 kDriftDegH(40.0, -25.0, 15.0);

Flight SimulatedFlight(std::uint64_t seed) {
  Flight f = sim::ToFlight(
      sim::Simulate(test::GroundAndFlightScenario(kRestS, kDriftDegH, kArwDegPerSqrtH), {seed}));
  f.model.heading_sigma_deg = 1.0;
  f.model.attitude_sigma_deg = 0.5;
  return f;
}

KalmanOptions Kalman() {
  KalmanOptions o;
  o.drift_sigma_deg_per_h = 200.0;
  o.arw_deg_per_sqrt_h = kArwDegPerSqrtH;
  o.vrw_mps_per_sqrt_h = 0.3;
  o.attitude_sigma_deg = 0.5;
  o.heading_sigma_deg = 1.0;
  o.velocity_sigma_mps = 0.2;
  return o;
}

Vec3 DegH(const Vec3& v) { return v * units::kRadPerSecToDegPerHour; }

TEST(Stationary, TheDetectorFindsTheTwoMinutesAtRestAndNothingInFlight) {
  const Flight f = SimulatedFlight(1);
  const std::vector<StationarySegment> s = DetectStationarySegments(f);
  ASSERT_EQ(s.size(), 2u);
  const double t0 = NsToSeconds(f.initial.t_ns), t1 = NsToSeconds(f.imu.back().t_ns);
  // The first starts with the flight (no margin there); each ends within a window and its
  // margin of where the motion starts or after it stops.
  EXPECT_NEAR(NsToSeconds(s[0].from_ns), t0, 1e-6);
  EXPECT_NEAR(NsToSeconds(s[0].to_ns), t0 + kRestS - 1.0, 2.5);
  EXPECT_NEAR(NsToSeconds(s[1].to_ns), t1 - 1.0, 1.5);
  EXPECT_NEAR(NsToSeconds(s[1].from_ns), t1 - kRestS + 1.0, 3.0);
  // Every IMU epoch strictly inside the airborne part is outside the segments.
  for (const ImuSample& imu : f.imu) {
    const double t = NsToSeconds(imu.t_ns);
    if (t > t0 + kRestS + 2.0 && t < t1 - kRestS - 2.0) {
      ASSERT_FALSE(InSegment(s, imu.t_ns)) << t;
    }
  }
  Flight off = f;
  off.stationary.detect = false;
  EXPECT_TRUE(DetectStationarySegments(off).empty());
}

TEST(Stationary, TheStaticMethodMatchesTheTruthWithinItsSigma) {
  const Flight f = SimulatedFlight(1);
  const DriftEstimate e = StaticEstimator().Run(f);
  const Vec3 err = DegH(e.drift_b) - kDriftDegH, sg = DegH(e.sigma_b);
  std::printf("static: error [%.2f %.2f %.2f] sigma [%.2f %.2f %.2f] deg/h\n", err.x(), err.y(),
              err.z(), sg.x(), sg.y(), sg.z());
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(err(i)), 2.0 * sg(i)) << "axis " << i;
    // The sigma is the noise's: no smaller than ARW / sqrt(T) over the 4 minutes at rest, and not
    // inflated beyond the unknown heading of the second segment.
    EXPECT_GT(sg(i), 0.9 * kArwDegPerSqrtH / std::sqrt((2 * kRestS - 5.0) / 3600.0));
    EXPECT_LT(sg(i), 8.0);
  }
  // The segments agree (a constant drift): no warm-up warning.
  for (const std::string& n : e.diagnostics.notes) EXPECT_EQ(n.find("disagree"), std::string::npos);
  // A flight with no rest: no estimate, and it says so.
  Flight moving = f;
  moving.stationary.detect = false;
  const DriftEstimate none = StaticEstimator().Run(moving);
  EXPECT_TRUE(none.drift_b.array().isNaN().all());
  ASSERT_FALSE(none.diagnostics.notes.empty());
  EXPECT_NE(none.diagnostics.notes[0].find("no stationary segment"), std::string::npos);
}

TEST(Stationary, SegmentsWithDifferentDriftsRaiseTheWarmUpWarning) {
  // A drift that changes by 30 deg/h on x between the two rests (a warm-up).
  Flight f = SimulatedFlight(1);
  const TimeNs mid = f.imu[f.imu.size() / 2].t_ns;
  TimeNs prev = f.initial.t_ns;
  for (ImuSample& s : f.imu) {
    if (s.t_ns > mid)
      s.dtheta_b.x() += units::DegPerHourToRadPerSec(30.0) * DtSeconds(prev, s.t_ns);
    prev = s.t_ns;
  }
  const DriftEstimate e = StaticEstimator().Run(f);
  bool warned = false;
  for (const std::string& n : e.diagnostics.notes)
    warned |= n.find("warning: axis x: the stationary segments disagree") != std::string::npos;
  EXPECT_TRUE(warned);
  // The combined sigma on x covers the two values: at least a third of their difference.
  EXPECT_GT(DegH(e.sigma_b).x(), 30.0 / 3.0);
}

TEST(Stationary, ZeroVelocityUpdatesMakeTheKalmanSigmasSmaller) {
  const Flight f = SimulatedFlight(2);
  Flight no_zupt = f;
  no_zupt.stationary.zupt = false;
  const DriftEstimate with = KalmanEstimator(Kalman(), false).Run(f);
  const DriftEstimate without = KalmanEstimator(Kalman(), false).Run(no_zupt);
  const Vec3 ew = DegH(with.drift_b) - kDriftDegH, sw = DegH(with.sigma_b);
  const Vec3 eo = DegH(without.drift_b) - kDriftDegH, so = DegH(without.sigma_b);
  std::printf("kalman with ZUPT: error [%.2f %.2f %.2f] sigma [%.2f %.2f %.2f] deg/h\n", ew.x(),
              ew.y(), ew.z(), sw.x(), sw.y(), sw.z());
  std::printf("kalman without:   error [%.2f %.2f %.2f] sigma [%.2f %.2f %.2f] deg/h\n", eo.x(),
              eo.y(), eo.z(), so.x(), so.y(), so.z());
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(sw(i), so(i)) << "axis " << i;
    EXPECT_LT(std::abs(ew(i)), 3.0 * sw(i)) << "axis " << i;
    EXPECT_LT(std::abs(eo(i)), 3.0 * so(i)) << "axis " << i;
  }
  double zupts = 0.0;
  for (const auto& fig : with.diagnostics.figures)
    if (fig.first == "zupt_updates") zupts = fig.second;
  EXPECT_GT(zupts, 200.0);  // about one a second over the two rests
}

}  // namespace
}  // namespace driftlab

namespace driftlab {
namespace {

TEST(Stationary, StaticErrorsOverTwelveSeedsAreUnbiasedAndTheirNeesIsInTheBand) {
  // NEES: sum over seeds and axes of (error / sigma)^2, chi-square with 36 dof; 95 % band
  // [21.3, 54.4]. The mean error per axis stays within 3 standard errors of zero.
  double nees = 0.0;
  Vec3 sum = Vec3::Zero(), sum2 = Vec3::Zero();
  const int n = 12;
  for (int seed = 1; seed <= n; ++seed) {
    const Flight f = SimulatedFlight(static_cast<std::uint64_t>(100 + seed));
    const DriftEstimate e = StaticEstimator().Run(f);
    const Vec3 err = DegH(e.drift_b) - kDriftDegH, sg = DegH(e.sigma_b);
    nees += err.cwiseQuotient(sg).squaredNorm();
    sum += err;
    sum2 += err.cwiseProduct(err);
  }
  const Vec3 mean = sum / n;
  const Vec3 sd = (sum2 / n - mean.cwiseProduct(mean)).cwiseSqrt();
  std::printf(
      "static over %d seeds: NEES %.1f (36 dof), mean error [%.2f %.2f %.2f], sd [%.2f "
      "%.2f %.2f] deg/h\n",
      n, nees, mean.x(), mean.y(), mean.z(), sd.x(), sd.y(), sd.z());
  EXPECT_GT(nees, 21.3);
  EXPECT_LT(nees, 54.4);
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(mean(i)), 3.0 * sd(i) / std::sqrt(n)) << i;
}

}  // namespace
}  // namespace driftlab
