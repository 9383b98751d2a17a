// The gate's lock-out limit: a run of consecutive rejections longer than max_lockout_s opens
// the gate for one measurement; isolated outliers and GNSS outages never do. On a flight whose
// filter starts with a heading error far outside its prior, the limit is what lets it recover.
#include "driftlab/estimators/gate_lockout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "driftlab/core/units.h"
#include "driftlab/estimators/kalman_estimator.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
TimeNs At(double s) { return SecondsToNs(s); }

TEST(GateLockout, OpensOnlyAfterARunOfRejectionsLongerThanTheLimit) {
  GateLockout g(13.8, 5.0);
  EXPECT_EQ(g.GateAt(At(0.0)), 13.8);
  g.Record(At(0.0), true);
  // Rejections at 1 Hz from t = 1 s: the run is 5 s long at t = 6 s, longer after.
  for (int t = 1; t <= 6; ++t) {
    EXPECT_EQ(g.GateAt(At(t)), 13.8) << t;
    g.Record(At(t), false);
  }
  EXPECT_EQ(g.GateAt(At(7.0)), kInf);
  g.Record(At(7.0), true);  // the forced update
  EXPECT_EQ(g.forced_updates(), 1);
  EXPECT_EQ(g.GateAt(At(8.0)), 13.8);  // a new run starts from scratch
  g.Record(At(8.0), false);
  EXPECT_EQ(g.GateAt(At(9.0)), 13.8);
}

TEST(GateLockout, IsolatedOutliersAndOutagesNeverOpenIt) {
  GateLockout g(13.8, 5.0);
  for (int t = 0; t < 99; ++t) {
    EXPECT_EQ(g.GateAt(At(t)), 13.8);
    g.Record(At(t), t % 3 != 0);  // every third epoch an outlier
  }
  // An outlier, a 60-s outage, another outlier: two rejections are not a lock-out...
  g.Record(At(99.0), false);
  g.Record(At(160.0), false);
  EXPECT_EQ(g.GateAt(At(161.0)), 13.8);
  EXPECT_EQ(g.forced_updates(), 0);
  // ... a third one is (the run is 62 s long).
  g.Record(At(161.0), false);
  EXPECT_EQ(g.GateAt(At(162.0)), kInf);
}

TEST(GateLockout, ZeroLimitOrNoGateNeverForces) {
  GateLockout never(13.8, 0.0);
  for (int t = 0; t < 100; ++t) never.Record(At(t), false);
  EXPECT_EQ(never.GateAt(At(100.0)), 13.8);
  GateLockout open(kInf, 5.0);
  EXPECT_EQ(open.GateAt(At(0.0)), kInf);
  open.Record(At(0.0), true);
  EXPECT_EQ(open.forced_updates(), 0);
}

// A 20-minute helicopter flight started with a 20 deg heading error while the filter's prior
// says 0.5 deg: in the first turn every innovation is beyond the gate.
struct LockoutRun {
  DriftEstimate estimate;
  Vec3 truth_b;
};

LockoutRun RunWithHeadingError(double max_gate_lockout_s, bool accel_bias_states = false) {
  sim::Scenario sc = test::TwentyMinuteHeli(1.0);
  const sim::SimOutput s = sim::Simulate(sc, {});
  test::OptFlight f = sim::ToFlight(s);
  EulerAngles e = f.initial.euler();
  e.heading_rad += units::DegToRad(20.0);
  const NavState& i = f.initial;
  f.initial = MakeNavState(i.t_ns, i.lat_rad, i.lon_rad, i.h_m, i.v_n, e);
  f.kalman.max_gate_lockout_s = max_gate_lockout_s;
  f.kalman.accel_bias_states = accel_bias_states;
  KalmanEstimator k(f.kalman);
  return {k.Run(f), s.drift_b};
}

// The 8-state model (the paper's): with the accelerometer-bias states, the default, see below.
TEST(GateLockout, LetsTheClosedLoopFilterRecoverFromAHeadingErrorOutsideItsPrior) {
  const LockoutRun locked = RunWithHeadingError(0.0);
  const LockoutRun recovered = RunWithHeadingError(5.0);
  const double to_deg_h = units::kRadPerSecToDegPerHour;
  const Vec3 err_locked = (locked.estimate.drift_b - locked.truth_b) * to_deg_h;
  const Vec3 err_recovered = (recovered.estimate.drift_b - recovered.truth_b) * to_deg_h;
  std::printf("without the limit: %ld of %ld rejected, error [%.3f %.3f %.3f] deg/h\n",
              locked.estimate.diagnostics.rejected, locked.estimate.diagnostics.gnss_epochs,
              err_locked.x(), err_locked.y(), err_locked.z());
  const Vec3 sig = recovered.estimate.sigma_b * to_deg_h;
  std::printf("with 5 s: %ld rejected, error [%.3f %.3f %.3f] deg/h, sigma [%.3f %.3f %.3f]\n",
              recovered.estimate.diagnostics.rejected, err_recovered.x(), err_recovered.y(),
              err_recovered.z(), sig.x(), sig.y(), sig.z());
  EXPECT_GT(locked.estimate.diagnostics.rejected, locked.estimate.diagnostics.gnss_epochs / 2);
  EXPECT_LT(recovered.estimate.diagnostics.rejected,
            recovered.estimate.diagnostics.gnss_epochs / 10);
  // Recovered: within 0.05 deg/h and 3 sigma on every axis (the re-inflated covariance is
  // honest); locked out, the z drift is off by tens of sigma.
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(err_recovered(i)), 0.05) << i;
    EXPECT_LT(std::abs(err_recovered(i)), 3.0 * sig(i)) << i;
  }
  // Locked out, the filter gated most epochs and its z drift was off by tens of sigma: it
  // reports no estimate, and why.
  EXPECT_TRUE(locked.estimate.drift_b.array().isNaN().all());
  bool diverged = false;
  for (const std::string& n : locked.estimate.diagnostics.notes)
    diverged |=
        n.find("The filter diverged") == 0 && n.find("rejected by the gate") != std::string::npos;
  EXPECT_TRUE(diverged);
  EXPECT_GT(recovered.estimate.diagnostics.figures.size(), 0u);
  bool reported = false;
  for (const auto& [key, value] : recovered.estimate.diagnostics.figures)
    if (key == "gate_lockout_updates") reported = value > 0.0;
  EXPECT_TRUE(reported) << "summary.json reports the forced updates";
}

// The default 10-state model recovers as well, with an honest but wider z sigma: the lock-out
// re-inflates the accelerometer biases too, and the turns left after it tell them and the z
// drift apart less well (measured: error 0.94 deg/h, sigma 1.39, where 8 states give 0.05).
TEST(GateLockout, TheTenStateFilterRecoversWithinItsSigmas) {
  const LockoutRun recovered = RunWithHeadingError(5.0, true);
  const double to_deg_h = units::kRadPerSecToDegPerHour;
  const Vec3 err = (recovered.estimate.drift_b - recovered.truth_b) * to_deg_h;
  const Vec3 sig = recovered.estimate.sigma_b * to_deg_h;
  std::printf(
      "10 states, 5 s: %ld rejected, error [%.3f %.3f %.3f] deg/h, sigma [%.3f %.3f %.3f]\n",
      recovered.estimate.diagnostics.rejected, err.x(), err.y(), err.z(), sig.x(), sig.y(),
      sig.z());
  EXPECT_LT(recovered.estimate.diagnostics.rejected,
            recovered.estimate.diagnostics.gnss_epochs / 10);
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(err(i)), 3.0 * sig(i)) << i;
  EXPECT_LT(std::abs(err.x()), 0.05);
  EXPECT_LT(std::abs(err.y()), 0.05);
}

}  // namespace
}  // namespace driftlab
