// The X-8 log with 30-s GNSS gaps every 2 minutes (issue 13): no method returns a diverged
// number; each estimates within its sigmas of the uninterrupted run or gives no estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "driftlab/core/units.h"
#include "driftlab/estimators/compensation_estimator.h"
#include "driftlab/estimators/kalman_estimator.h"
#include "driftlab/estimators/static_estimator.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/solvers/smoother_estimator.h"
#include "test_util.h"

namespace driftlab {
namespace {

Vec3 DegH(const Vec3& v) { return v * units::kRadPerSecToDegPerHour; }

TEST(GnssGapsRealFlight, X8WithThirtySecondGapsEveryTwoMinutesNeverDiverges) {
  const io::FlightSetup s =
      io::LoadFlightSetup(test::SourcePath("configs/inertialnav_x8_testlog2.yaml"));
  Flight gaps = s.flight;
  gaps.gnss.clear();
  const TimeNs t0 = s.flight.initial.t_ns;
  for (const GnssSample& g : s.flight.gnss) {
    const double t = DtSeconds(t0, g.t_ns);
    if (std::fmod(t, 120.0) < 90.0) gaps.gnss.push_back(g);  // a 30-s gap at the end of every 2 min
  }
  ASSERT_LT(gaps.gnss.size(), s.flight.gnss.size() * 0.8);
  std::vector<std::unique_ptr<DriftEstimator>> methods;
  methods.push_back(std::make_unique<KalmanEstimator>(s.kalman, false));
  methods.push_back(std::make_unique<CompensationEstimator>(s.compensation));
  methods.push_back(std::make_unique<solvers::SmootherEstimator>(s.smoother));
  methods.push_back(std::make_unique<StaticEstimator>());
  for (auto& m : methods) {
    const DriftEstimate full = m->Run(s.flight);
    const DriftEstimate cut = m->Run(gaps);
    const Vec3 df = DegH(full.drift_b), dc = DegH(cut.drift_b), sf = DegH(full.sigma_b),
               sc = DegH(cut.sigma_b);
    std::printf(
        "%-12s full [%8.1f %8.1f %8.1f] +/- [%6.1f %6.1f %6.1f]; gaps [%8.1f %8.1f %8.1f] "
        "+/- [%6.1f %6.1f %6.1f] deg/h\n",
        m->name().c_str(), df.x(), df.y(), df.z(), sf.x(), sf.y(), sf.z(), dc.x(), dc.y(), dc.z(),
        sc.x(), sc.y(), sc.z());
    for (int i = 0; i < 3; ++i) {
      if (std::isnan(dc(i))) continue;  // no estimate on this axis (the note says why)
      // A MEMS unit: no number beyond the grade's 5000 deg/h prior range is an estimate.
      EXPECT_LT(std::abs(dc(i)), 5000.0) << m->name() << " axis " << i;
      if (std::isnan(df(i))) continue;
      // Within the sigmas of the two runs (they share most of the data: the difference is
      // smaller than the larger sigma by far more than this allows).
      EXPECT_LT(std::abs(dc(i) - df(i)), 3.0 * std::hypot(sc(i), sf(i)))
          << m->name() << " axis " << i;
    }
    if (!dc.allFinite()) {
      EXPECT_FALSE(cut.diagnostics.notes.empty()) << m->name();
    }
  }
}

}  // namespace
}  // namespace driftlab
