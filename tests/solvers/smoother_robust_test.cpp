// Robustness: 1 % of the GNSS epochs replaced by 5 m/s outliers (random horizontal direction)
// moves the smoother's estimate by less than 0.05 deg/h with the robust loss (Huber and Cauchy),
// and visibly more without it; the down-weighted epochs are the outliers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "driftlab/core/units.h"
#include "driftlab/sim/simulator.h"
#include "driftlab/solvers/smoother_estimator.h"
#include "test_util.h"

namespace driftlab::solvers {
namespace {

constexpr double kToDegH = units::kRadPerSecToDegPerHour;

// 6000 epochs, 60 outliers
sim::Scenario TwentyMinuteHeli() { return test::TwentyMinuteHeli(5); }

DriftEstimate Estimate(const sim::Scenario& sc, SmootherRobustLoss loss) {
  SmootherOptions o = test::SmootherNoiseOf(sc);
  o.robust_loss = loss;
  const SmootherRun run = RunSmoother(sim::ToFlight(sim::Simulate(sc, {})), o);
  EXPECT_TRUE(run.converged);
  return run.estimate;
}

TEST(SmootherRobustness, OnePercentOfFiveMpsOutliers) {
  sim::Scenario clean = TwentyMinuteHeli();
  sim::Scenario dirty = clean;
  dirty.gnss.outlier_fraction = 0.01;  // the same seed: the same noise, plus the outliers
  dirty.gnss.outlier_mps = 5.0;

  const DriftEstimate ref = Estimate(clean, SmootherRobustLoss::kHuber);
  const DriftEstimate huber = Estimate(dirty, SmootherRobustLoss::kHuber);
  const DriftEstimate cauchy = Estimate(dirty, SmootherRobustLoss::kCauchy);
  const DriftEstimate none = Estimate(dirty, SmootherRobustLoss::kNone);
  const Vec3 d_huber = (huber.drift_b - ref.drift_b) * kToDegH;
  const Vec3 d_cauchy = (cauchy.drift_b - ref.drift_b) * kToDegH;
  const Vec3 d_none = (none.drift_b - ref.drift_b) * kToDegH;
  std::printf(
      "shift by the outliers [deg/h]: Huber [%.4f %.4f %.4f], Cauchy [%.4f %.4f %.4f], "
      "no robust loss [%.4f %.4f %.4f]\n",
      d_huber.x(), d_huber.y(), d_huber.z(), d_cauchy.x(), d_cauchy.y(), d_cauchy.z(), d_none.x(),
      d_none.y(), d_none.z());
  std::printf(
      "sigma [deg/h]: clean [%.4f %.4f %.4f], Huber [%.4f %.4f %.4f], none [%.4f %.4f "
      "%.4f]\n",
      ref.sigma_b.x() * kToDegH, ref.sigma_b.y() * kToDegH, ref.sigma_b.z() * kToDegH,
      huber.sigma_b.x() * kToDegH, huber.sigma_b.y() * kToDegH, huber.sigma_b.z() * kToDegH,
      none.sigma_b.x() * kToDegH, none.sigma_b.y() * kToDegH, none.sigma_b.z() * kToDegH);
  std::printf("down-weighted epochs: clean %ld, with outliers %ld of %ld\n",
              ref.diagnostics.rejected, huber.diagnostics.rejected, huber.diagnostics.gnss_epochs);
  EXPECT_LT(d_huber.cwiseAbs().maxCoeff(), 0.05);
  EXPECT_LT(d_cauchy.cwiseAbs().maxCoeff(), 0.05);
  // Without the loss the same outliers pull the estimate several times further (here about a
  // sigma of z), with Huber they move it by a small fraction of a sigma.
  EXPECT_GT(d_none.cwiseAbs().maxCoeff(), 0.02);
  EXPECT_GT(d_none.norm(), 4.0 * d_huber.norm());
  EXPECT_LT(d_huber.cwiseAbs().maxCoeff(), 0.25 * ref.sigma_b.maxCoeff() * kToDegH);
  // The robust loss sets aside about the 60 outliers on top of the clean flight's 3-sigma tail.
  const long extra = huber.diagnostics.rejected - ref.diagnostics.rejected;
  EXPECT_GT(extra, 45);
  EXPECT_LT(extra, 75);
}

}  // namespace
}  // namespace driftlab::solvers
