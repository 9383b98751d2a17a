// MEMS-class flight: drifts of tens of deg/h, ARW 0.3 deg/sqrt(h), aggressive turns (10-12 deg/s),
// climbs and speed changes over an hour. The closed loop keeps the linearisation at the truth and
// converges to within 1 deg/h; the open loop's free-inertial errors reach hundreds of m/s and
// its linear model no longer describes them.
#include <gtest/gtest.h>

#include "driftlab/core/units.h"
#include "driftlab/estimators/kalman_estimator.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

sim::Segment Straight(double s) {
  sim::Segment g;
  g.type = sim::Segment::Type::kStraight;
  g.duration_s = s;
  return g;
}
sim::Segment Turn(double angle_deg, double rate_deg_s) {
  sim::Segment g;
  g.type = sim::Segment::Type::kTurn;
  g.angle_deg = angle_deg;
  g.rate_deg_s = rate_deg_s;
  return g;
}
sim::Segment Climb(double height_m) {
  sim::Segment g;
  g.type = sim::Segment::Type::kClimb;
  g.height_m = height_m;
  g.rate_mps = 5.0;
  return g;
}
sim::Segment Speed(double to_mps) {
  sim::Segment g;
  g.type = sim::Segment::Type::kSpeed;
  g.to_mps = to_mps;
  g.accel_mps2 = 1.0;
  return g;
}

TEST(KalmanMems, ClosedLoopConvergesWhereOpenLoopDoesNot) {
  sim::Scenario sc = test::HeliScenario();
  sc.name = "mems_aggressive_60min";
  sc.imu.rate_hz = 50.0;
  sc.imu.gyro_drift_deg_per_h = Vec3(40.0, -30.0, 24.0);
  sc.imu.arw_deg_per_sqrt_h = 0.3;
  sc.imu.vrw_mps_per_sqrt_h = 0.05;
  sc.gnss.sigma_v_mps = 0.1;
  sc.profile.speed_mps = 30.0;
  sc.profile.segments.clear();
  for (int rep = 0; rep < 6; ++rep) {
    for (const sim::Segment& s :
         {Straight(60), Turn(180, 10), Straight(60), Turn(-270, 10), Straight(60), Climb(200),
          Turn(360, 12), Speed(45), Straight(90), Turn(-180, 10), Climb(-200), Speed(30),
          Turn(-90, 10), Straight(60)})
      sc.profile.segments.push_back(s);
  }
  ASSERT_GT(sc.profile.DurationS(), 3400.0);
  const sim::SimOutput so = sim::Simulate(sc, {});
  test::OptFlight f = sim::ToFlight(so);
  // The filter told what class of unit it is.
  f.kalman.drift_sigma_deg_per_h = 50.0;
  f.kalman.arw_deg_per_sqrt_h = 0.3;
  f.kalman.vrw_mps_per_sqrt_h = 0.05;

  f.kalman.mode = KalmanMode::kClosedLoop;
  const DriftEstimate closed = KalmanEstimator(f.kalman).Run(f);
  f.kalman.mode = KalmanMode::kOpenLoop;
  const DriftEstimate open = KalmanEstimator(f.kalman).Run(f);

  const Vec3 ec = (closed.drift_b - so.drift_b) * units::kRadPerSecToDegPerHour;
  const Vec3 sc_ = closed.sigma_b * units::kRadPerSecToDegPerHour;
  const Vec3 eo = (open.drift_b - so.drift_b) * units::kRadPerSecToDegPerHour;
  std::printf("MEMS closed loop: error [%.3f, %.3f, %.3f] deg/h, sigma [%.3f, %.3f, %.3f]\n",
              ec.x(), ec.y(), ec.z(), sc_.x(), sc_.y(), sc_.z());
  std::printf("MEMS open loop:   error [%.3f, %.3f, %.3f] deg/h, %ld of %ld epochs gated out\n",
              eo.x(), eo.y(), eo.z(), open.diagnostics.rejected, open.diagnostics.gnss_epochs);
  for (int a = 0; a < 3; ++a) {
    EXPECT_LT(std::abs(ec(a)), 1.0) << a;
    EXPECT_LT(std::abs(ec(a)), 3.0 * sc_(a)) << a;
  }
  EXPECT_GT(eo.cwiseAbs().maxCoeff(), 3.0);
  EXPECT_FALSE(open.diagnostics.notes.empty());
}

}  // namespace
}  // namespace driftlab
