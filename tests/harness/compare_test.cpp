// The comparison harness: the transient measure, and the protocol with a known-answer estimator.
#include "driftlab/harness/compare.h"

#include <gtest/gtest.h>

#include "driftlab/core/units.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

constexpr double kDegH = units::kDegPerHourToRadPerSec;

TEST(Transient, EndsWhenTheEstimateStaysInsideTheBand) {
  std::vector<DriftHistorySample> h;
  for (int k = 0; k <= 100; ++k) {
    DriftHistorySample s;
    s.t_ns = SecondsToNs(10.0 * k);
    // Converges to 2 deg/h; outside the 0.1 deg/h band until t = 400 s, with one excursion at 600.
    const double x = (k < 40 ? 3.0 : 2.0) + (k == 60 ? 0.5 : 0.0);
    s.drift_b = Vec3(x, -1.5, kNaN) * kDegH;
    h.push_back(s);
  }
  const Vec3 truth = Vec3(2.0, -1.5, 1.0) * kDegH;
  EXPECT_DOUBLE_EQ(TransientTimeS(h, 0, truth, Vec3::Constant(kNaN), 0.1 * kDegH), 610.0);
  // A wider band from a large final sigma hides the excursion.
  EXPECT_DOUBLE_EQ(TransientTimeS(h, 0, truth, Vec3(0.3, 0.3, 0.3) * kDegH, 0.1 * kDegH), 400.0);
  EXPECT_TRUE(std::isnan(TransientTimeS({}, 0, truth, truth, 0.1)));
}

/// Returns the truth as its estimate: the protocol must then remove most of the velocity error.
class OracleEstimator : public DriftEstimator {
 public:
  std::string name() const override { return "oracle"; }
  DriftEstimate Run(const Flight& f) override {
    DriftEstimate e;
    e.drift_b = *f.truth_drift_b;
    e.sigma_b = Vec3::Constant(0.01 * kDegH);
    DriftHistorySample s;
    s.t_ns = f.imu.back().t_ns;
    s.drift_b = e.drift_b;
    e.history = {s};
    return e;
  }
};

TEST(Compare, KnownAnswerEstimatorRemovesTheDriftInducedVelocityError) {
  sim::Scenario sc = test::HeliScenario();
  sc.profile.segments.resize(4);
  sc.imu.rate_hz = 50;
  const Flight flight = sim::ToFlight(sim::Simulate(sc, {}));
  std::vector<std::unique_ptr<DriftEstimator>> est;
  est.push_back(std::make_unique<OracleEstimator>());
  int progress_calls = 0;
  const ComparisonResult r =
      RunComparison(flight, est, CompareOptions{}, [&](const std::string&, int i, int n) {
        ++progress_calls;
        EXPECT_LE(i, n);
      });
  EXPECT_EQ(progress_calls, 3);
  ASSERT_EQ(r.methods.size(), 1u);
  const MethodComparison& m = r.methods[0];
  EXPECT_EQ(m.estimate.method, "oracle");
  ASSERT_TRUE(m.error_b.has_value());
  EXPECT_LT(m.error_b->norm(), 1e-15);
  EXPECT_EQ(m.after.velocity_error.size(), r.before.velocity_error.size());
  EXPECT_GT(r.before.stats.rms_e_mps, 20.0 * m.after.stats.rms_e_mps);
  EXPECT_GT(r.before.stats.rms_n_mps, 20.0 * m.after.stats.rms_n_mps);
}

}  // namespace
}  // namespace driftlab
