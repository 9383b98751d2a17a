// Filter consistency (Monte Carlo): 20 seeds of a 20-minute helicopter flight in the default
// mode; the average NEES of the three drift states at the end must lie in the two-sided 95 %
// band of chi-square(3 x 20) / 20, and the mean NIS of the innovations near 2.
#include <gtest/gtest.h>

#include "driftlab/core/units.h"
#include "driftlab/estimators/kalman_track.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

TEST(KalmanConsistency, AverageDriftNeesInsideTheChiSquareBand) {
  sim::Scenario sc = test::HeliScenario();
  sc.imu.rate_hz = 50.0;
  sc.profile.segments.resize(5);  // straight, 90 deg turn, straight, 180 deg turn, straight
  sc.profile.segments.back().duration_s = 400.0;
  ASSERT_NEAR(sc.profile.DurationS(), 1200.0, 60.0);
  const int kSeeds = 20;
  double nees_sum = 0.0, nis_sum = 0.0;
  long nis_n = 0;
  Vec3 err_sum = Vec3::Zero();
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const sim::SimOutput so = sim::Simulate(sc, {static_cast<std::uint64_t>(seed)});
    const test::OptFlight f = sim::ToFlight(so);
    const KalmanTrack tr = RunKalmanClosedLoop(f, f.kalman, false);
    const Vec3 e = tr.drift_b.back() - so.drift_b;
    const Mat3 P = tr.P_final.block<3, 3>(kDriftX, kDriftX);
    nees_sum += e.dot(P.ldlt().solve(e));
    err_sum += e;
    for (const InnovationSample& in : tr.innovations) {
      nis_sum += in.nis;
      ++nis_n;
    }
  }
  const double nees = nees_sum / kSeeds;
  const double nis = nis_sum / nis_n;
  // chi-square with 60 dof: 2.5 % and 97.5 % quantiles 40.48 and 83.30.
  const double lo = 40.48 / kSeeds, hi = 83.30 / kSeeds;
  const Vec3 mean_err = err_sum / kSeeds * units::kRadPerSecToDegPerHour;
  std::printf(
      "average drift NEES %.2f (95 %% band [%.2f, %.2f]), mean NIS %.3f, mean error "
      "[%.4f, %.4f, %.4f] deg/h\n",
      nees, lo, hi, nis, mean_err.x(), mean_err.y(), mean_err.z());
  EXPECT_GT(nees, lo);
  EXPECT_LT(nees, hi);
  EXPECT_NEAR(nis, 2.0, 0.1);
}

}  // namespace
}  // namespace driftlab
