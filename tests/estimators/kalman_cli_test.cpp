// `driftlab estimate FLIGHT.yaml --method kalman --smooth --out DIR` on a simulated flight written
// to files: drift.csv with the header, drift_kalman_rts.csv, and summary.json with both
// methods, their drift, sigma, wall time and error against truth.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "driftlab/io/simulation_files.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(KalmanCli, EstimateWritesDriftCsvAndSummaryJson) {
  const fs::path dir =
      fs::temp_directory_path() / ("driftlab_kalman_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir / "flight");
  sim::Scenario sc = test::HeliScenario();
  sc.profile.segments.resize(4);  // 13 minutes
  sc.imu.rate_hz = 50;
  sc.gnss.latency_s = 0.7;
  io::WriteSimulation(sim::Simulate(sc, {}), (dir / "flight").string());
  {
    std::ofstream y(dir / "flight" / "flight.yaml", std::ios::app);
    y << "kalman: {mode: closed_loop, history_interval_s: 10.0, drift_sigma_deg_per_h: 5.0}\n";
  }
  const std::string cmd = std::string(DRIFTLAB_CLI) + " estimate " +
                          (dir / "flight" / "flight.yaml").string() +
                          " --method kalman --smooth --out " + (dir / "out").string() + " > " +
                          (dir / "log.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadAll(dir / "log.txt");

  const std::string csv = ReadAll(dir / "out" / "drift.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t_s,drift_x_deg_per_h,drift_y_deg_per_h,drift_z_deg_per_h,sigma_x_deg_per_h,"
            "sigma_y_deg_per_h,sigma_z_deg_per_h");
  const long rows = std::count(csv.begin(), csv.end(), '\n') - 1;
  EXPECT_NEAR(rows, sc.profile.DurationS() / 10.0, 3.0);  // history_interval_s from the YAML
  EXPECT_TRUE(fs::exists(dir / "out" / "drift_kalman_rts.csv"));

  const std::string json = ReadAll(dir / "out" / "summary.json");
  for (const char* key :
       {"\"methods\"", "\"kalman\"", "\"kalman_rts\"", "\"drift_deg_per_h\"", "\"sigma_deg_per_h\"",
        "\"wall_s\"", "\"error_deg_per_h\"", "\"nis_mean\"", "\"transient_z_s\""})
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
  fs::remove_all(dir);
}

// A bad `kalman:` key in the flight YAML is reported by file and key, and nothing is written.
TEST(KalmanCli, UnknownKalmanKeyIsAnInputError) {
  const fs::path dir =
      fs::temp_directory_path() / ("driftlab_kalman_cli_bad_" + std::to_string(::getpid()));
  fs::create_directories(dir / "flight");
  sim::Scenario sc = test::HeliScenario();
  sc.profile.segments.resize(1);
  sc.profile.segments[0].duration_s = 20.0;
  sc.imu.rate_hz = 50;
  io::WriteSimulation(sim::Simulate(sc, {}), (dir / "flight").string());
  {
    std::ofstream y(dir / "flight" / "flight.yaml", std::ios::app);
    y << "kalman: {mode: closed_loop, arw_deg_per_h: 0.1}\n";
  }
  const std::string cmd = std::string(DRIFTLAB_CLI) + " estimate " +
                          (dir / "flight" / "flight.yaml").string() + " --method kalman --out " +
                          (dir / "out").string() + " > " + (dir / "log.txt").string() + " 2>&1";
  EXPECT_NE(std::system(cmd.c_str()), 0);
  const std::string log = ReadAll(dir / "log.txt");
  EXPECT_NE(log.find("kalman.arw_deg_per_h"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace driftlab
