// Held-out GNSS validation (issue 14): the plan, the jackknife, and the must-show on a simulated
// MEMS flight: scored on withheld GNSS the true drift ranks first and a drift 5 deg/h off on one
// axis is significantly worse, where the whole-flight before/after velocity RMS cannot tell.
#include "driftlab/harness/heldout_validation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "cli_util.h"
#include "driftlab/core/units.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/simulation_files.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

constexpr double kDegH = units::kDegPerHourToRadPerSec;  // deg/h -> rad/s

Flight GnssEvery(double dt_s, double duration_s) {
  Flight f;
  f.initial.t_ns = 0;
  for (int i = 1; i * dt_s <= duration_s + 1e-9; ++i) {
    GnssSample g;
    g.t_ns = SecondsToNs(i * dt_s);
    f.gnss.push_back(g);
  }
  return f;
}

TEST(HeldOutPlan, BlocksInterleaveIntoFoldsAfterTheBurnIn) {
  const Flight f = GnssEvery(1.0, 600.0);  // GNSS at 1..600 s
  HeldOutOptions o;                        // 30-s blocks, 4 folds, 120-s burn-in
  const HeldOutPlan p = PlanHeldOut(f, o);
  ASSERT_TRUE(p.unavailable.empty()) << p.unavailable;
  EXPECT_EQ(p.blocks, 16);  // (600 - 120) / 30
  for (size_t k = 0; k < f.gnss.size(); ++k) {
    const long t = static_cast<long>(f.gnss[k].t_ns / kNsPerSecond);  // whole seconds
    if (t <= 120) {
      EXPECT_EQ(p.fold_of_epoch[k], -1) << t;
      continue;
    }
    const int block = static_cast<int>((t - 121) / 30);
    EXPECT_EQ(p.block_of_epoch[k], block) << t;
    EXPECT_EQ(p.fold_of_epoch[k], block % 4) << t;
  }
  // Training on fold 2 keeps every epoch but fold 2's 4 blocks of 30.
  const Flight tr = TrainingFlight(f, p, 2);
  EXPECT_EQ(tr.gnss.size(), f.gnss.size() - 4 * 30);
  for (const GnssSample& g : tr.gnss) {
    const long t = static_cast<long>(g.t_ns / kNsPerSecond);
    if (t > 120) {
      EXPECT_NE(((t - 121) / 30) % 4, 2) << t;
    }
  }
}

TEST(HeldOutPlan, AShortFlightHasNoPlanAndSaysWhy) {
  const Flight f = GnssEvery(1.0, 300.0);  // 6 blocks after the burn-in: fewer than 2 per fold
  const HeldOutPlan p = PlanHeldOut(f, HeldOutOptions{});
  EXPECT_NE(p.unavailable.find("6 blocks"), std::string::npos) << p.unavailable;
}

TEST(HeldOutJackknife, MatchesTheFormula) {
  // Leave-one-out values 1, 2, 3, 6 on x: mean 3, sum of squares 14, (n-1)/n = 3/4.
  const std::vector<Vec3> x = {Vec3(1, 5, kNaN), Vec3(2, 5, 0), Vec3(3, 5, 0), Vec3(6, 5, 0)};
  const Vec3 s = JackknifeSigma(x);
  EXPECT_NEAR(s.x(), std::sqrt(14.0 * 0.75), 1e-12);
  EXPECT_EQ(s.y(), 0.0);
  EXPECT_TRUE(std::isnan(s.z()));
}

TEST(HeldOutGyroCorrection, SubtractsTheDriftOverEachInterval) {
  Flight f;
  f.initial.t_ns = SecondsToNs(1.0);
  for (double t : {1.5, 2.0, 3.0}) {
    ImuSample s;
    s.t_ns = SecondsToNs(t);
    f.imu.push_back(s);
  }
  const Flight c = WithGyroCorrection(f, Vec3(1.0, -2.0, 0.5));
  EXPECT_NEAR(c.imu[0].dtheta_b.x(), -0.5, 1e-12);  // 0.5 s from the initial time
  EXPECT_NEAR(c.imu[2].dtheta_b.y(), 2.0, 1e-12);   // 1 s
  EXPECT_NEAR(c.imu[1].dtheta_b.z(), -0.25, 1e-12);
}

/// The MEMS flight of issue 12 with the flight file giving the grade and the noise.
io::FlightSetup MemsFlight(const test::TempDir& dir) {
  const sim::Scenario sc = test::MemsScenario(1200.0, 0.3);
  io::WriteSimulation(sim::Simulate(sc, {2}), dir.path().string());
  std::string y = test::ReadFile(dir / "flight.yaml");
  const size_t imu = y.find("imu: {");
  y.replace(imu, y.find('}', imu) - imu + 1,
            "imu: {file: imu.csv, format: increments, axes: rfu, grade: mems, "
            "arw_deg_per_sqrt_h: 0.3, vrw_mps_per_sqrt_h: 0.3}");
  std::ofstream(dir / "flight.yaml") << y;
  return io::LoadFlightSetup(dir / "flight.yaml");
}

TEST(HeldOutMems, TheTrueDriftRanksFirstAndFiveDegPerHourOffIsSignificantlyWorse) {
  const test::TempDir dir("heldout_mems");
  const io::FlightSetup setup = MemsFlight(dir);
  const Flight& flight = setup.flight;
  ASSERT_TRUE(flight.truth_drift_b);
  const Vec3 truth = *flight.truth_drift_b;
  const HeldOutPlan plan = PlanHeldOut(flight, HeldOutOptions{});
  ASSERT_TRUE(plan.unavailable.empty()) << plan.unavailable;

  struct Candidate {
    const char* name;
    Vec3 drift_b;
  };
  const std::vector<Candidate> candidates = {
      {"truth", truth},
      {"x+5", truth + Vec3(5.0 * kDegH, 0, 0)},
      {"y-5", truth + Vec3(0, -5.0 * kDegH, 0)},
      {"z+5", truth + Vec3(0, 0, 5.0 * kDegH)},  // the vertical gyro: scored, weakly (below)
  };
  std::vector<HeldOutRow> rows;
  std::vector<double> whole_flight_rms;
  for (const Candidate& c : candidates) {
    rows.push_back(
        ScoreHeldOut(flight, plan, setup.kalman, c.name, std::vector<Vec3>(plan.folds, c.drift_b)));
    const FreeInertialResult fi = RunFreeInertial(flight, c.drift_b, /*keep_nav=*/false);
    whole_flight_rms.push_back(std::hypot(fi.stats.rms_e_mps, fi.stats.rms_n_mps));
  }
  CompareWithBest(&rows);
  for (size_t i = 0; i < rows.size(); ++i)
    std::printf(
        "%-6s held-out RMS %.4f m/s over %ld epochs, paired t vs %s %.2f; whole-flight "
        "free-inertial RMS %.2f m/s\n",
        rows[i].name.c_str(), rows[i].rms_h_mps, rows[i].epochs, rows[i].paired.best.c_str(),
        rows[i].paired.t, whole_flight_rms[i]);

  // Held out: the truth is best, and 5 deg/h off on a horizontal axis is significantly worse.
  // On the vertical gyro 5 deg/h only turns the heading by 0.04 deg over a 30-s coast (2 cm/s
  // at 30 m/s): worse than the truth, but not significantly (t about 1.4; docs/validation.md).
  EXPECT_EQ(rows[0].paired.best, "truth");
  EXPECT_GT(rows[0].epochs, 1500);  // 36 blocks of 30 s at 5 Hz
  for (size_t i = 1; i < rows.size(); ++i)
    EXPECT_GT(rows[i].rms_h_mps, rows[0].rms_h_mps) << rows[i].name;
  for (size_t i : {1, 2})
    EXPECT_TRUE(rows[i].paired.significantly_worse) << rows[i].name << " t " << rows[i].paired.t;
  // The whole-flight free-inertial RMS does not rank the truth first: the free run from the
  // initial state is dominated by the initial errors and the ARW walk, and some wrong drift
  // bends it closer to the GNSS.
  bool some_wrong_drift_looks_better = false;
  for (size_t i = 1; i < rows.size(); ++i)
    some_wrong_drift_looks_better |= whole_flight_rms[i] < whole_flight_rms[0];
  EXPECT_TRUE(some_wrong_drift_looks_better);
}

// A row scored only on the folds where it had an estimate is measured on other data: it is not
// the best while some row scored every fold.
TEST(HeldOutBest, APartlyScoredRowIsNotTheBestWhileACompleteOneExists) {
  auto row = [](const std::string& name, double rms, std::vector<std::string> failures) {
    HeldOutRow r;
    r.name = name;
    r.rms_h_mps = rms;
    r.fold_failure = std::move(failures);
    r.block_mse_m2ps2 = {rms * rms, rms * rms};
    return r;
  };
  std::vector<HeldOutRow> rows = {row("kalman", 18.9, {"", "", "", ""}),
                                  row("smoother", 13.5, {"diverged", "diverged", "diverged", ""}),
                                  row("raw", 29.1, {})};
  CompareWithBest(&rows);
  for (const HeldOutRow& r : rows) EXPECT_EQ(r.paired.best, "kalman") << r.name;
  // With no complete row, the partial ones are all there is.
  std::vector<HeldOutRow> partial = {row("a", 5.0, {"x", ""}), row("b", 4.0, {"", "y"})};
  CompareWithBest(&partial);
  EXPECT_EQ(partial[0].paired.best, "b");

  // The table's words: a partly scored row says on how many folds (the X-8 smoother with the
  // noise in imu: read "not significantly worse than the best" on one fold of four).
  EXPECT_EQ(HeldOutVerdict(rows[0]), "best");
  EXPECT_EQ(HeldOutVerdict(rows[1]),
            rows[1].paired.significantly_worse
                ? "significantly worse than the best (scored on 1 of 4 folds: the others gave no "
                  "estimate)"
                : "not significantly worse than the best (scored on 1 of 4 folds: the others gave "
                  "no estimate)");
  EXPECT_EQ(HeldOutVerdict(row("none", kNaN, {"x", "y"})), "not scored (no estimate)");
  HeldOutRow worse = row("worse", 40.0, {"", ""});
  worse.paired.significantly_worse = true;
  EXPECT_EQ(HeldOutVerdict(worse), "significantly worse than the best");
}

}  // namespace
}  // namespace driftlab
