// The smoother through the real CLI on a simulated flight written to files (with a 0.7 s GNSS
// latency): `estimate --method smoother` writes drift.csv and summary.json with the sigmas,
// `refine` writes the corrected imu.csv and the smoothed nav.csv, and a bad `smoother:` key is
// an input error that writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_util.h"
#include "driftlab/core/units.h"
#include "driftlab/io/drift_io.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/imu_reader.h"
#include "driftlab/io/nav_io.h"
#include "driftlab/io/simulation_files.h"
#include "driftlab/sim/simulator.h"
#include "driftlab/solvers/refinement.h"
#include "test_util.h"

namespace driftlab {
namespace {

namespace fs = std::filesystem;

void WriteFlight(const test::TempDir& dir, const std::string& smoother_yaml, double minutes_hint) {
  sim::Scenario sc = test::HeliScenario();
  sc.profile.segments.resize(minutes_hint > 5 ? 4 : 1);
  if (minutes_hint <= 5) sc.profile.segments[0].duration_s = 60.0 * minutes_hint;
  sc.imu.rate_hz = 50;
  sc.gnss.latency_s = 0.7;
  fs::create_directories(dir.path() / "flight");
  io::WriteSimulation(sim::Simulate(sc, {}), dir / "flight");
  std::ofstream y(dir / "flight/flight.yaml", std::ios::app);
  y << smoother_yaml;
}

TEST(SmootherCli, EstimateAndRefineWriteTheirFiles) {
  const test::TempDir dir("smoother_cli");
  WriteFlight(dir, "smoother: {arw_deg_per_sqrt_h: 0.005, vrw_mps_per_sqrt_h: 0.01}\n", 13);
  const std::string yaml = dir / "flight/flight.yaml";

  const test::CliResult est =
      test::RunCli("estimate " + yaml + " --method smoother --out " + (dir / "est"));
  ASSERT_EQ(est.exit_code, 0) << est.output;
  const std::string csv = test::ReadFile(dir / "est/drift.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), io::kDriftHeader);
  const std::string json = test::ReadFile(dir / "est/summary.json");
  for (const char* key : {"\"smoother\"", "\"drift_deg_per_h\"", "\"sigma_deg_per_h\"",
                          "\"error_deg_per_h\"", "\"iterations\"", "\"covariance_ok\"",
                          "\"initial_attitude_error_deg\"", "Weakest direction"})
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
  EXPECT_EQ(json.find("null"), std::string::npos) << json;  // every sigma finite

  const test::CliResult ref = test::RunCli("refine " + yaml + " --out " + (dir / "ref"));
  ASSERT_EQ(ref.exit_code, 0) << ref.output;
  for (const char* f : {"imu.csv", "nav.csv", "drift.csv", "summary.json"})
    EXPECT_TRUE(fs::exists(dir.path() / "ref" / f)) << f;
  EXPECT_NE(test::ReadFile(dir / "ref/summary.json").find("\"gyro_correction_deg_per_h\""),
            std::string::npos);

  // imu.csv is the raw log minus the smoother's correction (the in-process run on the same
  // files gives the same correction), to the file's print precision.
  const io::FlightSetup setup = io::LoadFlightSetup(yaml, {true});
  const Flight& flight = setup.flight;
  const solvers::SmootherRun run = solvers::RunSmoother(flight, setup.smoother);
  const io::ImuLog log = io::ReadImu(dir / "ref/imu.csv", {});
  ASSERT_EQ(log.samples.size(), flight.imu.size());
  EXPECT_EQ(log.t_start_ns, flight.initial.t_ns);
  double max_diff = 0.0;
  TimeNs prev = flight.initial.t_ns;
  for (size_t k = 0; k < flight.imu.size(); ++k) {
    const double dt = DtSeconds(prev, flight.imu[k].t_ns);
    const Vec3 expected = flight.imu[k].dtheta_b - run.drift_b * dt;
    max_diff = std::max(max_diff, (log.samples[k].dtheta_b - expected).cwiseAbs().maxCoeff());
    prev = flight.imu[k].t_ns;
  }
  EXPECT_LT(max_diff, 1e-11);
  // The removed drift is the truth to within the smoother's accuracy on 13 minutes.
  EXPECT_LT(
      (run.drift_b - *flight.truth_drift_b).cwiseAbs().maxCoeff() * units::kRadPerSecToDegPerHour,
      0.2);

  // nav.csv is the smoothed trajectory: close to the truth at every row.
  const std::vector<NavState> nav = io::ReadNav(dir / "ref/nav.csv");
  ASSERT_GT(nav.size(), 100u);
  double v_max = 0.0;
  size_t j = 0;
  for (const NavState& s : nav) {
    while (j < flight.truth.size() && flight.truth[j].t_ns < s.t_ns) ++j;
    if (j < flight.truth.size() && flight.truth[j].t_ns == s.t_ns)
      v_max = std::max(v_max, (s.v_n - flight.truth[j].v_n).head<2>().norm());
  }
  EXPECT_LT(v_max, 0.05);
}

TEST(SmootherCli, BadSmootherKeyIsAnInputErrorAndWritesNothing) {
  const test::TempDir dir("smoother_cli_bad");
  WriteFlight(dir, "smoother: {robust_loss: tukey, arw_deg_per_h: 0.1, solver: {threads: 2}}\n", 1);
  const test::CliResult r =
      test::RunCli("refine " + (dir / "flight/flight.yaml") + " --out " + (dir / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  for (const char* what : {"smoother.robust_loss", "huber|cauchy|none", "smoother.arw_deg_per_h",
                           "smoother.solver.threads"})
    EXPECT_NE(r.output.find(what), std::string::npos) << what << "\n" << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

TEST(SmootherCli, RefineWithoutAnEstimateWritesNothing) {
  // One linear iteration cannot be weighed against its sigma: the smoother gives no estimate
  // ("did not settle"), and refine must not write a log corrected by where it stopped.
  const test::TempDir dir("smoother_cli_no_estimate");
  WriteFlight(dir, "smoother: {formulation: linear, max_iterations: 1}\n", 1);
  const std::string yaml = dir / "flight/flight.yaml";
  const test::CliResult est =
      test::RunCli("estimate " + yaml + " --method smoother --out " + (dir / "est"));
  ASSERT_EQ(est.exit_code, 0) << est.output;
  EXPECT_NE(test::ReadFile(dir / "est/summary.json").find("\"verdict\": \"failed\""),
            std::string::npos);
  const test::CliResult r = test::RunCli("refine " + yaml + " --out " + (dir / "ref"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("the smoother gave no estimate"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did not settle"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "ref"));
}

}  // namespace
}  // namespace driftlab
