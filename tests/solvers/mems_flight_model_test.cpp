// A MEMS-class flight whose file gives only `imu: {grade: mems, arw_deg_per_sqrt_h: 0.3,
// vrw_mps_per_sqrt_h: 0.3}` (issue 12): the smoother and the Kalman filter (accelerometer-bias
// states on, the default), started from that flight model, land within 2 sigma of the truth with
// sigmas at the ARW floor ARW/sqrt(T) (0.52 deg/h for 20 minutes; within 1.5x of it on x and y),
// and over 20 seeds their errors match their sigmas (average NEES inside the 95 % band).
// Without the flight model the smoother claimed 0.02-0.04 deg/h. Feeding back every correction
// (kalman.feedback: all) the filter diverges on seed 1 of this turn-heavy flight: the 5000 deg/h
// prior lets a z drift of -7000 deg/h into the mechanization in the first straight, and the
// heading is 50 deg off at the first turn; the default (auto) then filters the flight again
// feeding back only what it has determined.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli_util.h"
#include "driftlab/core/units.h"
#include "driftlab/estimators/kalman_estimator.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/simulation_files.h"
#include "driftlab/sim/simulator.h"
#include "driftlab/solvers/smoother_estimator.h"
#include "test_util.h"

namespace driftlab {
namespace {

constexpr double kDurationS = 1200.0;
constexpr double kArwDegPerSqrtH = 0.3;

sim::Scenario MemsTwentyMinutes() { return test::MemsScenario(kDurationS, kArwDegPerSqrtH); }

/// The simulated flight through its files, with the flight file saying only the grade and the
/// two noise densities (what a user of a MEMS unit would write).
io::FlightSetup MemsFlight(const sim::Scenario& sc, std::uint64_t seed, const test::TempDir& dir,
                           bool declare) {
  io::WriteSimulation(sim::Simulate(sc, {seed}), dir.path().string());
  std::string y = test::ReadFile(dir / "flight.yaml");
  const size_t imu = y.find("imu: {");
  const size_t end = y.find('}', imu);
  y.replace(imu, end - imu + 1,
            declare ? "imu: {file: imu.csv, format: increments, axes: rfu, grade: mems, "
                      "arw_deg_per_sqrt_h: 0.3, vrw_mps_per_sqrt_h: 0.3}"
                    : "imu: {file: imu.csv, format: increments, axes: rfu}");
  std::ofstream(dir / "flight.yaml") << y;
  return io::LoadFlightSetup(dir / "flight.yaml");
}

struct Result {
  Vec3 error_deg_h, sigma_deg_h;
};

Result Smoother(const io::FlightSetup& s, double* flagged_axes = nullptr) {
  const solvers::SmootherRun r = solvers::RunSmoother(s.flight, s.smoother);
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.iterations, 5);
  if (flagged_axes)
    for (const auto& [key, value] : r.estimate.diagnostics.figures)
      if (key == "constancy_inconsistent_axes") *flagged_axes += value;
  const double k = units::kRadPerSecToDegPerHour;
  return {(r.estimate.drift_b - *s.flight.truth_drift_b) * k, r.estimate.sigma_b * k};
}

Result Kalman(const io::FlightSetup& s) {
  EXPECT_TRUE(s.kalman.accel_bias_states);  // the default
  const DriftEstimate k = KalmanEstimator(s.kalman, false).Run(s.flight);
  EXPECT_TRUE(k.drift_b.allFinite())
      << (k.diagnostics.notes.empty() ? std::string() : k.diagnostics.notes.back());
  const double c = units::kRadPerSecToDegPerHour;
  return {(k.drift_b - *s.flight.truth_drift_b) * c, k.sigma_b * c};
}

void Print(const char* what, const Result& r) {
  std::printf("%-9s error [%7.3f %7.3f %7.3f] sigma [%.3f %.3f %.3f] deg/h\n", what,
              r.error_deg_h.x(), r.error_deg_h.y(), r.error_deg_h.z(), r.sigma_deg_h.x(),
              r.sigma_deg_h.y(), r.sigma_deg_h.z());
}

TEST(MemsFlightModel, GradeMemsGivesSigmasAtTheArwFloorAndEstimatesWithinTwoSigma) {
  const sim::Scenario sc = MemsTwentyMinutes();
  ASSERT_NEAR(sc.profile.DurationS(), kDurationS, 1e-6);
  test::TempDir dir("mems_model");
  const io::FlightSetup s = MemsFlight(sc, 1, dir, true);
  EXPECT_EQ(s.flight.model.grade, "mems");
  const double floor = kArwDegPerSqrtH / std::sqrt(kDurationS / 3600.0);  // 0.52 deg/h
  for (const auto& [name, r] : {std::pair<const char*, Result>{"smoother", Smoother(s)},
                                std::pair<const char*, Result>{"kalman", Kalman(s)}}) {
    SCOPED_TRACE(name);
    Print(name, r);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT(std::abs(r.error_deg_h(i)), 2.0 * r.sigma_deg_h(i)) << "axis " << i;
      EXPECT_GE(r.sigma_deg_h(i), floor) << "axis " << i << ": below the ARW floor";
    }
    for (int i = 0; i < 2; ++i) EXPECT_LT(r.sigma_deg_h(i), 1.5 * floor) << "axis " << i;
  }
  // The same flight with no sensor declared: the note names the grade that was assumed.
  test::TempDir dir2("mems_model_undeclared");
  const io::FlightSetup u = MemsFlight(sc, 1, dir2, false);
  ASSERT_FALSE(u.flight.model.notes.empty());
  EXPECT_NE(u.flight.model.notes[0].find("assumed imu.grade: tactical"), std::string::npos)
      << u.flight.model.notes[0];
}

TEST(MemsFlightModel, NeesOfTwentySeedsIsInsideTheBandForTheSmootherAndTheFilter) {
  const sim::Scenario sc = MemsTwentyMinutes();
  constexpr int kSeeds = 20;
  double nees_smoother = 0.0, nees_kalman = 0.0, flagged_axes = 0.0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    test::TempDir dir("mems_nees_" + std::to_string(seed));
    const io::FlightSetup s = MemsFlight(sc, static_cast<std::uint64_t>(seed), dir, true);
    ASSERT_TRUE(s.smoother.ConstancyCheckRuns());  // the mems grade's prior: auto runs it
    const Result m = Smoother(s, &flagged_axes);
    nees_smoother += m.error_deg_h.cwiseQuotient(m.sigma_deg_h).squaredNorm();
    const Result k = Kalman(s);
    nees_kalman += k.error_deg_h.cwiseQuotient(k.sigma_deg_h).squaredNorm();
  }
  // The sum of 20 NEES of 3 drifts ~ chi2(60): 2.5 % and 97.5 % points 40.48 and 83.30.
  std::printf("MEMS 20 seeds: average NEES smoother %.2f, kalman %.2f (band [%.2f, %.2f])\n",
              nees_smoother / kSeeds, nees_kalman / kSeeds, 40.48 / kSeeds, 83.30 / kSeeds);
  // The drift is constant: the check's chi-square at 1 % flags about 0.6 of the 60 axes
  // (binomial; more than 3 has a probability of 0.3 %).
  std::printf("drift-constancy check: %.0f of %d axes flagged\n", flagged_axes, 3 * kSeeds);
  EXPECT_LE(flagged_axes, 3.0);
  EXPECT_GT(nees_smoother, 40.48);
  EXPECT_LT(nees_smoother, 83.30);
  EXPECT_GT(nees_kalman, 40.48);
  EXPECT_LT(nees_kalman, 83.30);
}

bool HasNote(const DriftEstimate& e, const std::string& start) {
  for (const std::string& n : e.diagnostics.notes)
    if (n.find(start) == 0) return true;
  return false;
}

double Figure(const DriftEstimate& e, const std::string& name) {
  for (const auto& [n, v] : e.diagnostics.figures)
    if (n == name) return v;
  return kNaN;
}

TEST(MemsFlightModel,
     FeedingBackEveryCorrectionDivergesAndAutoFiltersAgainFeedingBackTheDetermined) {
  // feedback: all (every correction fed back at once, the closed loop of before): on seed 1 it
  // diverges (errors of 1e6 deg/h) and must say so and give no number. feedback: determined
  // converges (no restart), and the default, auto, runs all, sees the divergence and gives the
  // determined run with a note; on seed 2, where all does not diverge, auto is all.
  const sim::Scenario sc = MemsTwentyMinutes();
  test::TempDir dir("mems_kalman_feedback");
  const io::FlightSetup s = MemsFlight(sc, 1, dir, true);
  ASSERT_EQ(s.kalman.feedback, KalmanFeedback::kAuto);  // the default
  KalmanOptions all = s.kalman, det = s.kalman;
  all.feedback = KalmanFeedback::kAll;
  det.feedback = KalmanFeedback::kDetermined;
  const DriftEstimate a = KalmanEstimator(all, false).Run(s.flight);
  EXPECT_TRUE(a.drift_b.array().isNaN().all());
  EXPECT_TRUE(HasNote(a, "The filter diverged"));
  const DriftEstimate d = KalmanEstimator(det, false).Run(s.flight);
  ASSERT_TRUE(d.drift_b.allFinite());
  EXPECT_GT(Figure(d, "withheld_epochs"), 0.0);
  const DriftEstimate u = KalmanEstimator(s.kalman, false).Run(s.flight);
  ASSERT_TRUE(u.drift_b.allFinite());
  EXPECT_EQ(u.drift_b, d.drift_b);
  EXPECT_EQ(Figure(u, "feedback_restarted"), 1.0);
  EXPECT_TRUE(HasNote(u, "feeding back every correction the filter diverged"));

  test::TempDir dir2("mems_kalman_feedback_2");
  const io::FlightSetup s2 = MemsFlight(sc, 2, dir2, true);
  all.feedback = KalmanFeedback::kAll;
  const DriftEstimate a2 = KalmanEstimator(all, false).Run(s2.flight);
  const DriftEstimate u2 = KalmanEstimator(s2.kalman, false).Run(s2.flight);
  ASSERT_TRUE(a2.drift_b.allFinite());
  EXPECT_EQ(u2.drift_b, a2.drift_b);
  EXPECT_EQ(Figure(u2, "feedback_restarted"), 0.0);
  EXPECT_EQ(Figure(u2, "withheld_epochs"), 0.0);
}

}  // namespace
}  // namespace driftlab
