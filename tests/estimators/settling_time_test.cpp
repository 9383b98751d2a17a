// SettlingTimeS on a track's times and drifts (what the Kalman estimator uses, without a copy
// into DriftHistorySample) gives what it gives on the same history as samples.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "driftlab/estimators/kalman_track.h"

namespace driftlab {
namespace {

TEST(SettlingTime, TimesAndDriftsGiveWhatTheSamplesGive) {
  std::mt19937_64 rng(31);
  std::normal_distribution<double> n01;
  std::vector<TimeNs> t_ns;
  std::vector<Vec3> drift_b;
  std::vector<DriftHistorySample> history;
  const Vec3 final_b(1e-5, -2e-5, 3e-5);
  for (int k = 0; k < 500; ++k) {
    // A decaying transient around the final value, with NaN on z in a stretch.
    const double decay = std::exp(-k / 60.0);
    Vec3 d = final_b + decay * 1e-5 * Vec3(n01(rng), n01(rng), n01(rng));
    if (k >= 100 && k < 150) d.z() = kNaN;
    t_ns.push_back(1000000000LL + k * 100000000LL);
    drift_b.push_back(d);
    DriftHistorySample h;
    h.t_ns = t_ns.back();
    h.drift_b = d;
    history.push_back(h);
  }
  const Vec3 band(1e-7, 2e-7, 5e-8);
  const Vec3 from_samples = SettlingTimeS(history, final_b, band);
  const Vec3 from_track = SettlingTimeS(t_ns, drift_b, final_b, band);
  for (int a = 0; a < 3; ++a) {
    EXPECT_GT(from_samples(a), 1.0) << "axis " << a << ": the transient is seen";
    EXPECT_LT(from_samples(a), 49.9) << "axis " << a << ": and ends inside the history";
    EXPECT_EQ(from_track(a), from_samples(a)) << "axis " << a;
  }
  // An axis without a final value has no settling time; an empty history none at all.
  const Vec3 no_z(final_b.x(), final_b.y(), kNaN);
  EXPECT_TRUE(std::isnan(SettlingTimeS(t_ns, drift_b, no_z, band).z()));
  EXPECT_TRUE(std::isnan(SettlingTimeS({}, {}, final_b, band).x()));
  EXPECT_THROW(SettlingTimeS(t_ns, {}, final_b, band), std::logic_error);
}

}  // namespace
}  // namespace driftlab
