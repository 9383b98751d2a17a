// The verdict per method (issue 14): ok / doubtful / failed from the method's own statistics and
// the held-out fold spread; a failed method reports no number.
#include "driftlab/harness/verdict.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "cli_util.h"
#include "driftlab/core/units.h"
#include "driftlab/estimators/compensation_estimator.h"
#include "driftlab/estimators/kalman_estimator.h"
#include "driftlab/harness/compare.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/scenario_loader.h"
#include "driftlab/io/simulation_files.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

constexpr double kDegH = units::kDegPerHourToRadPerSec;

DriftEstimate Healthy() {
  DriftEstimate e;
  e.method = "kalman";
  e.drift_b = Vec3(2, -1.5, 1) * kDegH;
  e.sigma_b = Vec3(0.1, 0.1, 0.2) * kDegH;
  e.diagnostics.gnss_epochs = e.diagnostics.updates = 100;
  for (int k = 0; k < 100; ++k) {
    InnovationSample s;
    s.nis = 2.0;
    e.diagnostics.innovations.push_back(s);
  }
  return e;
}

bool HasReason(const Verdict& v, const char* what) {
  for (const std::string& r : v.reasons)
    if (r.find(what) != std::string::npos) return true;
  return false;
}

TEST(Verdict, AHealthyEstimateIsOk) {
  const Verdict v = JudgeEstimate(Healthy(), Flight{}, nullptr, nullptr);
  EXPECT_EQ(v.level, VerdictLevel::kOk);
  EXPECT_TRUE(v.reasons.empty());
}

TEST(Verdict, NoEstimateIsFailedWithTheMethodsReason) {
  DriftEstimate e = Healthy();
  e.drift_b = e.sigma_b = Vec3::Constant(kNaN);
  e.diagnostics.notes.push_back("The filter diverged (a drift of 1e6 deg/h): no estimate.");
  const Verdict v = JudgeEstimate(e, Flight{}, nullptr, nullptr);
  EXPECT_EQ(v.level, VerdictLevel::kFailed);
  EXPECT_TRUE(HasReason(v, "diverged"));
}

TEST(Verdict, EachStatisticCanMakeItDoubtful) {
  {
    DriftEstimate e = Healthy();
    for (InnovationSample& s : e.diagnostics.innovations) s.nis = 9.0;
    const Verdict v = JudgeEstimate(e, Flight{}, nullptr, nullptr);
    EXPECT_EQ(v.level, VerdictLevel::kDoubtful);
    EXPECT_TRUE(HasReason(v, "NIS 9.0"));
  }
  {
    DriftEstimate e = Healthy();
    e.diagnostics.rejected = 30;
    EXPECT_TRUE(HasReason(JudgeEstimate(e, Flight{}, nullptr, nullptr), "30 of 100"));
    e.method = "compensation";  // its rejections are the manoeuvres: by design
    EXPECT_EQ(JudgeEstimate(e, Flight{}, nullptr, nullptr).level, VerdictLevel::kOk);
  }
  {
    DriftEstimate e = Healthy();
    e.diagnostics.figures.push_back({"gate_lockout_updates", 2.0});
    EXPECT_TRUE(HasReason(JudgeEstimate(e, Flight{}, nullptr, nullptr), "lock-out"));
  }
  {
    Flight f;
    f.model.drift_sigma_deg_per_h = 0.1;  // a prior the estimate of 2 deg/h is 20 sigma beyond
    EXPECT_TRUE(HasReason(JudgeEstimate(Healthy(), f, nullptr, nullptr), "beyond 5 sigma"));
  }
}

TEST(Verdict, TheHeldOutFoldSpreadJudgesTheSigma) {
  HeldOutRow row, raw;
  row.name = "kalman";
  row.fold_failure.assign(4, "");
  row.rms_h_mps = 0.5;
  raw.name = "raw";
  raw.rms_h_mps = 2.0;
  row.jackknife_sigma_b = Vec3(0.15, 0.08, 0.3) * kDegH;  // within 2x of 0.1 / 0.1 / 0.2
  EXPECT_EQ(JudgeEstimate(Healthy(), Flight{}, &row, &raw).level, VerdictLevel::kOk);

  row.jackknife_sigma_b.x() = 0.35 * kDegH;  // 3.5x the sigma: the data contradict it
  Verdict v = JudgeEstimate(Healthy(), Flight{}, &row, &raw);
  EXPECT_EQ(v.level, VerdictLevel::kDoubtful);
  EXPECT_TRUE(HasReason(v, "axis x: sigma 0.1 deg/h, but the held-out folds spread by 0.35"));
  // The spread is the sigma the data support: the comparison reports it instead.
  EXPECT_DOUBLE_EQ(v.sigma_b.x(), 0.35 * kDegH);
  EXPECT_TRUE(std::isnan(v.sigma_b.y()) && std::isnan(v.sigma_b.z()));

  row.jackknife_sigma_b.x() = 0.04 * kDegH;  // the sigma is 2.5x the spread: conservative
  EXPECT_TRUE(HasReason(JudgeEstimate(Healthy(), Flight{}, &row, &raw), "conservative"));

  row.jackknife_sigma_b.x() = 0.1 * kDegH;
  row.rms_h_mps = 3.0;  // predicts the withheld GNSS worse than no correction at all
  EXPECT_TRUE(HasReason(JudgeEstimate(Healthy(), Flight{}, &row, &raw), "worse than the raw"));

  row.rms_h_mps = 0.5;
  row.fold_failure[3] = "no estimate";
  EXPECT_TRUE(HasReason(JudgeEstimate(Healthy(), Flight{}, &row, &raw), "1 of 4 held-out folds"));
  // Most folds without an estimate: failed.
  row.fold_failure[1] = row.fold_failure[2] = "no estimate";
  Verdict f = JudgeEstimate(Healthy(), Flight{}, &row, &raw);
  EXPECT_EQ(f.level, VerdictLevel::kFailed);
  EXPECT_TRUE(HasReason(f, "3 of 4 held-out folds"));
}

TEST(Verdict, ACorrectionSignificantlyWorseThanTheRawGyrosIsFailed) {
  HeldOutRow row, raw;
  row.name = "kalman";
  raw.name = "raw";
  row.fold_failure.assign(4, "");
  row.jackknife_sigma_b = Vec3(0.1, 0.1, 0.2) * kDegH;
  for (int b = 0; b < 12; ++b) {
    raw.block_mse_m2ps2.push_back(1.0 + 0.1 * (b % 3));
    row.block_mse_m2ps2.push_back(raw.block_mse_m2ps2.back() * (2.0 + 0.2 * (b % 2)));
  }
  raw.rms_h_mps = 1.0;
  row.rms_h_mps = 1.5;
  const Verdict v = JudgeEstimate(Healthy(), Flight{}, &row, &raw);
  EXPECT_EQ(v.level, VerdictLevel::kFailed);
  EXPECT_TRUE(HasReason(v, "significantly worse than the raw gyros"));
  // Worse on a few blocks only, not significantly: doubtful.
  for (int b = 0; b < 12; ++b)
    row.block_mse_m2ps2[b] = raw.block_mse_m2ps2[b] * (b % 2 ? 0.8 : 1.3);
  EXPECT_EQ(JudgeEstimate(Healthy(), Flight{}, &row, &raw).level, VerdictLevel::kDoubtful);
}

/// A 1 deg/s bias on the vertical gyro of a unit declared tactical grade (prior 10 deg/h): the
/// filter leaves its prior far behind. The comparison reports the method failed, with a null
/// drift and the reason, never the number it diverged to.
TEST(Verdict, ADivergedSolveIsFailedWithANullDrift) {
  const test::TempDir dir("verdict_diverged");
  std::ofstream(dir / "scenario.yaml") << test::kShortScenario;
  sim::Scenario sc = io::LoadScenario(dir / "scenario.yaml");
  sc.imu.gyro_drift_deg_per_h = Vec3(0.0, 0.0, 3600.0);
  io::WriteSimulation(sim::Simulate(sc, {1}), dir.path().string());
  std::string y = test::ReadFile(dir / "flight.yaml");
  y.replace(y.find("axes: rfu"), 9, "axes: rfu, grade: tactical");
  std::ofstream(dir / "flight.yaml") << y;
  const io::FlightSetup setup = io::LoadFlightSetup(dir / "flight.yaml");
  ASSERT_EQ(setup.flight.model.grade, "tactical");

  std::vector<std::unique_ptr<DriftEstimator>> est;
  est.push_back(std::make_unique<KalmanEstimator>(setup.kalman));
  CompareOptions o;
  o.heldout_alignment = setup.kalman;
  const ComparisonResult r = RunComparison(setup.flight, est, o);
  ASSERT_EQ(r.methods.size(), 1u);
  const MethodComparison& m = r.methods[0];
  for (const std::string& why : m.verdict.reasons) std::printf("reason: %s\n", why.c_str());
  EXPECT_EQ(m.verdict.level, VerdictLevel::kFailed);
  EXPECT_TRUE(HasReason(m.verdict, "diverged"));
  EXPECT_FALSE(m.estimate.drift_b.array().isFinite().any());
  EXPECT_FALSE(m.estimate.sigma_b.array().isFinite().any());
}

/// Compensation on a 90-minute straight flight with a 2 deg/h z drift: the heading error the
/// loop cannot see (it grows by 3 deg over the flight) biases the east-channel feedback by
/// Omega cos(lat) Phi_U, and the x/y errors are many times the noise sigma. The verdict says so,
/// and the heading term it reports covers the error.
TEST(Verdict, CompensationSaysWhenTheHeadingErrorItCannotSeeDominates) {
  sim::Scenario sc = test::HeliScenario();
  sc.imu.rate_hz = 50;
  sc.imu.gyro_drift_deg_per_h = Vec3(1.0, -1.0, 2.0);
  sc.profile = test::StraightProfile(5400.0, 50.0);
  sc.profile.heading_deg = 30.0;
  test::OptFlight f = sim::ToFlight(sim::Simulate(sc, {7}));
  f.model.drift_sigma_deg_per_h = 2.0;  // the unit's class: drifts of about 2 deg/h
  f.model.heading_sigma_deg = 0.1;
  const DriftEstimate e = CompensationEstimator(f.compensation).Run(f);
  ASSERT_TRUE(std::isfinite(e.drift_b.x()) && std::isfinite(e.drift_b.y()));
  const Verdict v = JudgeEstimate(e, f, nullptr, nullptr);
  double heading[2] = {kNaN, kNaN};
  for (const auto& [k, val] : e.diagnostics.figures) {
    if (k == "heading_sigma_x_deg_per_h") heading[0] = val;
    if (k == "heading_sigma_y_deg_per_h") heading[1] = val;
  }
  for (int i = 0; i < 2; ++i) {
    const double err = (e.drift_b(i) - (*f.truth_drift_b)(i)) / kDegH;
    const double s = e.sigma_b(i) / kDegH;
    std::printf("axis %c: error %.3f deg/h, noise sigma %.3f, heading term %.3f deg/h\n", "xy"[i],
                err, s, heading[i]);
    EXPECT_LT(std::abs(err), 3.0 * std::hypot(s, heading[i])) << "xy"[i];
  }
  EXPECT_EQ(v.level, VerdictLevel::kDoubtful);
  EXPECT_TRUE(HasReason(v, "heading error the loop cannot see"));
}

}  // namespace
}  // namespace driftlab
