// The compensation estimator on the two bundled MEMS UAV flights (no truth: "runs, writes a
// history, numbers finite"), through `driftlab estimate --method compensation` on a simulated
// and a real flight, and the honesty of its batch-means standard error (Monte Carlo).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_util.h"
#include "driftlab/core/units.h"
#include "driftlab/estimators/compensation_estimator.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/simulation_files.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
constexpr double kDegH = units::kDegPerHourToRadPerSec;

double Figure(const DriftEstimate& e, const std::string& key) {
  for (const auto& [k, v] : e.diagnostics.figures)
    if (k == key) return v;
  return kNaN;
}

class CompensationRealFlight : public ::testing::TestWithParam<const char*> {};

TEST_P(CompensationRealFlight, RunsWritesAHistoryAndGivesFiniteNumbers) {
  const std::string path = test::SourcePath(GetParam());
  if (!fs::exists(path)) GTEST_SKIP() << path << " not there";
  test::OptFlight f = test::FromSetup(io::LoadFlightSetup(path));

  // As configured. These flights manoeuvre almost all the time (median |w_nb| 11-25 deg/s,
  // |a_h| 2-6 m/s^2), so the defaults leave next to nothing usable: the history is mostly gaps.
  const DriftEstimate e = CompensationEstimator(f.compensation).Run(f);
  EXPECT_EQ(e.method, "compensation");
  ASSERT_FALSE(e.history.empty());
  EXPECT_NEAR(static_cast<double>(e.history.size()), f.DurationS() * f.compensation.history_rate_hz,
              2.0);
  for (size_t i = 1; i < e.history.size(); ++i) ASSERT_GT(e.history[i].t_ns, e.history[i - 1].t_ns);
  for (const DriftHistorySample& h : e.history) EXPECT_TRUE(std::isnan(h.drift_b.z()));
  EXPECT_EQ(e.diagnostics.gnss_epochs, static_cast<long>(f.gnss.size()));
  EXPECT_EQ(e.diagnostics.updates + e.diagnostics.rejected, e.diagnostics.gnss_epochs);
  EXPECT_GT(Figure(e, "manoeuvres"), 0.0);
  EXPECT_FALSE(e.summary.empty());
  bool says_why = false;
  for (const std::string& n : e.diagnostics.notes)
    says_why |= n.find("manoeuvres cover") != std::string::npos;
  EXPECT_TRUE(says_why) << "a flight that is all manoeuvre says so and what to change";

  // The loop closed throughout (detection off) with a stiffer gain for MEMS drifts (K1 = 0.5:
  // standing tilt 2 d / K1 = 5 deg for 4000 deg/h instead of 23 deg): finite x and y.
  f.compensation.manoeuvre.enabled = false;
  f.compensation.k1_per_s = 0.5;
  f.compensation.settle_s = 10.0;
  f.compensation.batch_s = 20.0;
  const DriftEstimate c = CompensationEstimator(f.compensation).Run(f);
  EXPECT_TRUE(std::isfinite(c.drift_b.x()) && std::isfinite(c.drift_b.y()));
  EXPECT_TRUE(std::isfinite(c.sigma_b.x()) && std::isfinite(c.sigma_b.y()));
  EXPECT_TRUE(std::isnan(c.drift_b.z()));
  int finite = 0;
  for (const DriftHistorySample& h : c.history) finite += std::isfinite(h.drift_b.x());
  EXPECT_GT(finite, static_cast<int>(0.8 * c.history.size()));
  std::printf(
      "%s: as configured %ld of %ld epochs fed back, %.0f manoeuvres; closed loop K1 = "
      "0.5: x %.1f +/- %.1f, y %.1f +/- %.1f deg/h, |dV| RMS %.2f m/s\n",
      f.name.c_str(), e.diagnostics.updates, e.diagnostics.gnss_epochs, Figure(e, "manoeuvres"),
      c.drift_b.x() / kDegH, c.sigma_b.x() / kDegH, c.drift_b.y() / kDegH, c.sigma_b.y() / kDegH,
      Figure(c, "usable_dv_rms_mps"));
}

INSTANTIATE_TEST_SUITE_P(Bundled, CompensationRealFlight,
                         ::testing::Values("configs/inertialnav_x8_testlog2.yaml",
                                           "configs/umn_thor_flight75.yaml"));

TEST(CompensationCli, EstimateWritesDriftCsvAndSummaryJsonWithZNull) {
  test::TempDir tmp("comp_cli");
  sim::Scenario sc = test::HeliScenario();
  sc.profile.segments.resize(3);  // 12 minutes: straight, turn, straight
  sc.imu.rate_hz = 50;
  sc.gnss.latency_s = 0.7;
  fs::create_directories(tmp / "flight");
  io::WriteSimulation(sim::Simulate(sc, {}), tmp / "flight");
  const auto r = test::RunCli("estimate " + (tmp / "flight/flight.yaml") +
                              " --method compensation --out " + (tmp / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = test::ReadFile(tmp / "out/drift.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t_s,drift_x_deg_per_h,drift_y_deg_per_h,drift_z_deg_per_h,sigma_x_deg_per_h,"
            "sigma_y_deg_per_h,sigma_z_deg_per_h");
  const long rows = std::count(csv.begin(), csv.end(), '\n') - 1;
  EXPECT_NEAR(rows, sc.profile.DurationS(), 2.0);  // history_rate_hz = 1
  // A row inside the turn (300-335 s) is a gap: empty drift fields.
  const size_t at = csv.find("\n320.");
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(csv.substr(at + 1, csv.find('\n', at + 1) - at - 1).find(",,,,,,"), 10u)
      << csv.substr(at, 80);

  const Json s = Json::parse(test::ReadFile(tmp / "out/summary.json"));
  ASSERT_TRUE(s["methods"].contains("compensation"));
  const Json& m = s["methods"]["compensation"];
  EXPECT_TRUE(m["drift_deg_per_h"][2].is_null()) << "z is not estimated: null, not zero";
  EXPECT_TRUE(m["sigma_deg_per_h"][2].is_null());
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(std::abs(m["error_deg_per_h"][i].get<double>()), 0.2) << "axis " << i;
    EXPECT_GT(m["sigma_deg_per_h"][i].get<double>(), 0.0);
  }
  EXPECT_NEAR(m["diagnostics"]["k2_per_m"].get<double>(), 5.1e-4, 0.05e-4);
}

TEST(CompensationCli, RunsOnARealFlight) {
  const std::string path = test::SourcePath("configs/umn_thor_flight75.yaml");
  if (!fs::exists(path)) GTEST_SKIP() << path << " not there";
  test::TempDir tmp("comp_cli_real");
  const auto r = test::RunCli("estimate " + path + " --method compensation --out " + (tmp / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(tmp / "out/drift.csv"));
  const Json s = Json::parse(test::ReadFile(tmp / "out/summary.json"));
  EXPECT_TRUE(s["methods"]["compensation"]["drift_deg_per_h"][2].is_null());
}

TEST(CompensationConsistency, BatchMeansStandardErrorIsNotOptimistic) {
  // Ten 10-minute straight flights (heading 30 deg, no z drift, so only noise: GNSS 0.05 m/s
  // and ARW): the pooled mean of (error / sigma)^2 over x and y. An honest sigma gives ~1
  // (20 values: +-0.3); the batch means over 100 s are somewhat conservative here, because the
  // loop output is P^T (C d + Phi' + ...) and Phi is bounded, so adjacent batches anti-correlate.
  sim::Scenario sc = test::HeliScenario();
  sc.imu.rate_hz = 50;
  sc.imu.gyro_drift_deg_per_h.z() = 0.0;
  sc.profile = test::StraightProfile(600.0, 50.0);
  sc.profile.heading_deg = 30.0;
  double sum = 0.0, err2 = 0.0, sig = 0.0;
  const int n = 10;
  for (int k = 0; k < n; ++k) {
    const test::OptFlight f =
        sim::ToFlight(sim::Simulate(sc, {static_cast<std::uint64_t>(100 + k)}));
    const DriftEstimate e = CompensationEstimator(f.compensation).Run(f);
    const Eigen::Vector2d err = (e.drift_b - *f.truth_drift_b).head<2>();
    const Eigen::Vector2d s = e.sigma_b.head<2>();
    ASSERT_TRUE(std::isfinite(s.x()) && std::isfinite(s.y()));
    sum += (err.array() / s.array()).square().sum();
    err2 += err.squaredNorm();
    sig += s.squaredNorm();
  }
  const double mean_ratio2 = sum / (2 * n);
  std::printf(
      "Monte Carlo (%d x 10 min): RMS error %.4f deg/h, RMS sigma %.4f deg/h, mean "
      "(e/sigma)^2 %.3f\n",
      n, std::sqrt(err2 / (2 * n)) / kDegH, std::sqrt(sig / (2 * n)) / kDegH, mean_ratio2);
  EXPECT_LT(mean_ratio2, 2.0);   // not optimistic
  EXPECT_GT(mean_ratio2, 0.15);  // not uselessly pessimistic
}

}  // namespace
}  // namespace driftlab
