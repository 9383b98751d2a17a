// Consistency of the smoother's covariance: over 20 seeds of a 20-minute helicopter flight the
// spread of the drift errors matches the reported covariance (average NEES of the 3 drifts
// inside the two-sided 95 % chi-square band), and no single axis is biased.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "driftlab/core/units.h"
#include "driftlab/sim/simulator.h"
#include "driftlab/solvers/smoother_estimator.h"
#include "test_util.h"

namespace driftlab::solvers {
namespace {

// The consistency does not depend on the rate; 5 x fewer epochs
sim::Scenario TwentyMinuteHeli() { return test::TwentyMinuteHeli(2); }

TEST(SmootherMonteCarlo, NeesOfTwentySeedsIsInsideTheChiSquareBand) {
  const sim::Scenario sc = TwentyMinuteHeli();
  ASSERT_NEAR(sc.profile.DurationS(), 1200.0, 1e-6);
  SmootherOptions o = test::SmootherNoiseOf(sc);
  constexpr int kSeeds = 20;
  double nees_sum = 0.0;
  Vec3 mean_z = Vec3::Zero(), mean_z2 = Vec3::Zero();
  int converged = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const sim::SimOutput sim = sim::Simulate(sc, {static_cast<std::uint64_t>(seed)});
    const SmootherRun run = RunSmoother(sim::ToFlight(sim), o);
    converged += run.converged ? 1 : 0;
    const Vec3 err = run.estimate.drift_b - sim.drift_b;
    const Eigen::Matrix3d P = run.covariance_c.topLeftCorner<3, 3>();
    const double nees = err.dot(P.ldlt().solve(err));
    nees_sum += nees;
    const Vec3 z = err.cwiseQuotient(P.diagonal().cwiseSqrt());
    mean_z += z / kSeeds;
    mean_z2 += z.cwiseAbs2() / kSeeds;
    const Vec3 e = err * units::kRadPerSecToDegPerHour;
    std::printf(
        "seed %2d: error [%7.4f %7.4f %7.4f] deg/h, sigma [%.4f %.4f %.4f], NEES %5.2f, "
        "%d it\n",
        seed, e.x(), e.y(), e.z(), std::sqrt(P(0, 0)) * units::kRadPerSecToDegPerHour,
        std::sqrt(P(1, 1)) * units::kRadPerSecToDegPerHour,
        std::sqrt(P(2, 2)) * units::kRadPerSecToDegPerHour, nees, run.iterations);
  }
  const double anees = nees_sum / kSeeds;
  // sum of 20 NEES ~ chi2(60): 2.5 % and 97.5 % points 40.48 and 83.30.
  std::printf(
      "average NEES %.3f (95 %% band [%.3f, %.3f]); per-axis mean z [%.2f %.2f %.2f], "
      "rms z [%.2f %.2f %.2f]\n",
      anees, 40.48 / kSeeds, 83.30 / kSeeds, mean_z.x(), mean_z.y(), mean_z.z(),
      std::sqrt(mean_z2.x()), std::sqrt(mean_z2.y()), std::sqrt(mean_z2.z()));
  EXPECT_EQ(converged, kSeeds);
  EXPECT_GT(anees, 40.48 / kSeeds);
  EXPECT_LT(anees, 83.30 / kSeeds);
  // Per axis: the mean of 20 standard normals is within +-3/sqrt(20) = 0.67 (3 sigma).
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(mean_z(i)), 0.67) << "axis " << i;
}

}  // namespace
}  // namespace driftlab::solvers
