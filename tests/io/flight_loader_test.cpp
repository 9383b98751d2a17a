// The flight YAML: the issue's form loads; unknown keys, missing keys, wrong types and missing
// files are errors that name the file, the line and the key.
#include "driftlab/io/flight_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "driftlab/core/input_error.h"
#include "driftlab/core/units.h"
#include "driftlab/io/simulation_files.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab::io {
namespace {

namespace fs = std::filesystem;

class FlightLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("driftlab_flight_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    sim::Scenario sc = test::HeliScenario();
    sc.profile.segments.resize(2);
    sc.imu.rate_hz = 50;
    sc.gnss.latency_s = 0.7;
    const sim::SimOutput s = sim::Simulate(sc, {});
    io::WriteSimulation(s, dir_.string());
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string WriteYaml(const std::string& text) {
    const std::string p = (dir_ / "test.yaml").string();
    std::ofstream(p) << text;
    return p;
  }
  std::string ErrorOf(const std::string& yaml) {
    const std::string p = WriteYaml(yaml);
    try {
      LoadFlight(p);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

const char* kGood = R"(name: heli_moscow_60min
imu:   {file: imu.csv, format: increments, axes: rfu}
gnss:  {file: gnss.csv, latency_s: 0.7, sigma_v_mps: 0.05}
truth: {file: truth.csv, drift_deg_per_h: [2.0, -1.5, 1.0]}
initial: {t_s: 0.0, lat_deg: 55.75, lon_deg: 37.62, h_m: 600.0,
          v_enu_mps: [0.0, 50.0, 0.0], roll_deg: 0.0, pitch_deg: 0.0, heading_deg: 0.0}
)";

TEST_F(FlightLoaderTest, TheIssueFormLoads) {
  const Flight f = LoadFlight(WriteYaml(kGood), {/*truth_trajectory=*/true});
  EXPECT_EQ(f.name, "heli_moscow_60min");
  EXPECT_FALSE(f.imu.empty());
  EXPECT_FALSE(f.truth.empty());
  ASSERT_TRUE(f.truth_drift_b.has_value());
  EXPECT_NEAR(f.truth_drift_b->x(), 2.0 * units::kDegPerHourToRadPerSec, 1e-18);
  EXPECT_DOUBLE_EQ(f.gnss_latency_s, 0.7);
  // Times of validity are the logged times minus the latency.
  EXPECT_EQ(f.gnss.front().t_log_ns - f.gnss.front().t_ns, 700000000);
  EXPECT_NEAR(f.initial.v_n.y(), 50.0, 1e-12);
}

TEST_F(FlightLoaderTest, TheSimulatorsFlightYamlLoadsAsItIs) {
  const Flight f = LoadFlight((dir_ / "flight.yaml").string());
  EXPECT_GT(f.gnss.size(), 100u);
  EXPECT_DOUBLE_EQ(f.gnss_latency_s, 0.7);
}

TEST_F(FlightLoaderTest, ErrorsNameTheKeyAndLine) {
  std::string y = kGood;
  // Unknown key, reported with its line.
  EXPECT_NE(ErrorOf(y + "colour: red\n").find("test.yaml:7: colour: unknown key"),
            std::string::npos)
      << ErrorOf(y + "colour: red\n");
  // Unknown nested key.
  std::string nested = y;
  nested.replace(nested.find("latency_s"), 9, "latency");
  EXPECT_NE(ErrorOf(nested).find("gnss.latency: unknown key"), std::string::npos)
      << ErrorOf(nested);
  // Missing required key.
  std::string missing = y;
  missing.replace(missing.find("h_m: 600.0,"), 11, "");
  EXPECT_NE(ErrorOf(missing).find("initial.h_m: missing required key"), std::string::npos)
      << ErrorOf(missing);
  // Wrong type.
  std::string wrong = y;
  wrong.replace(wrong.find("0.7"), 3, "fast");
  EXPECT_NE(
      ErrorOf(wrong).find("test.yaml:3: gnss.latency_s: expected a finite number, got 'fast'"),
      std::string::npos)
      << ErrorOf(wrong);
  // Wrong list length.
  std::string list = y;
  list.replace(list.find("[0.0, 50.0, 0.0]"), 16, "[0.0, 50.0]");
  EXPECT_NE(ErrorOf(list).find("initial.v_enu_mps: expected a list of 3 numbers"),
            std::string::npos);
  // A file that does not exist.
  std::string nofile = y;
  nofile.replace(nofile.find("imu.csv"), 7, "nope.csv");
  EXPECT_NE(ErrorOf(nofile).find("imu.file: file '"), std::string::npos) << ErrorOf(nofile);
  EXPECT_NE(ErrorOf(nofile).find("nope.csv' does not exist"), std::string::npos);
  // Every problem at once.
  const std::string all = ErrorOf(wrong + "colour: red\n");
  EXPECT_NE(all.find("colour"), std::string::npos);
  EXPECT_NE(all.find("latency_s"), std::string::npos);
  // Bad enum.
  std::string fmt = y;
  fmt.replace(fmt.find("format: increments"), 18, "format: binary");
  EXPECT_NE(
      ErrorOf(fmt).find("imu.format: expected one of increments|rates|inertialnav_x8|umn_thor"),
      std::string::npos);
  // YAML syntax.
  EXPECT_NE(ErrorOf("imu: {file: [\n").find("YAML syntax error"), std::string::npos);
}

TEST_F(FlightLoaderTest, GnssWithoutOverlapIsAnError) {
  std::string y = kGood;
  y.replace(y.find("t_s: 0.0"), 8, "t_s: 0.0");
  y += "end_t_s: 0.05\n";
  const std::string msg = ErrorOf(y);
  EXPECT_NE(msg.find("GNSS has no overlap with the IMU time span"), std::string::npos) << msg;
}

TEST_F(FlightLoaderTest, AnImuGapIsAnErrorOrASplitWithAWarning) {
  const std::string corpus = test::SourcePath("tests/data/bad_input");
  std::string y = test::ReadFileText(corpus + "/imu_gap/flight.yaml");
  const std::string dir = corpus + "/imu_gap/";
  auto at = [&](std::string text) {
    // Paths of the corpus case, read from here.
    size_t p;
    while ((p = text.find("file: ")) != std::string::npos && text.compare(p + 6, 1, "/") != 0)
      text.replace(p, 6, "file:@" + dir);
    for (size_t q; (q = text.find("file:@")) != std::string::npos;) text.replace(q, 6, "file: ");
    return text;
  };
  EXPECT_NE(ErrorOf(at(y)).find("imu.csv:251: gap of 3.1 s"), std::string::npos) << ErrorOf(at(y));
  std::string split = y;
  split.replace(split.find("axes: rfu}"), 10, "axes: rfu, on_gap: split}");
  const Flight f = LoadFlight(WriteYaml(at(split)));
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_NE(f.warnings[0].find("imu.csv:251: IMU gap of 3.1"), std::string::npos) << f.warnings[0];
  EXPECT_NEAR(NsToSeconds(f.imu.back().t_ns), 24.8,
              1e-9);  // the last row before the 24.8-27.9 s gap
  for (size_t k = 1; k < f.imu.size(); ++k) EXPECT_LE(f.imu[k].t_ns - f.imu[k - 1].t_ns, 100000000);
  for (const GnssSample& g : f.gnss) EXPECT_LE(g.t_ns, f.imu.back().t_ns);
}

TEST_F(FlightLoaderTest, BundledRealFlightConfigsLoad) {
  for (const char* c : {"configs/inertialnav_x8_testlog2.yaml", "configs/umn_thor_flight75.yaml"}) {
    const Flight f = LoadFlight(test::SourcePath(c));
    EXPECT_GT(f.DurationS(), 300.0) << c;
    EXPECT_GT(f.gnss.size(), 300u) << c;
  }
  const Flight thor = LoadFlight(test::SourcePath("configs/umn_thor_flight75.yaml"));
  ASSERT_TRUE(thor.onboard_gyro_bias.has_value());
  // README: final EKF biases p -0.0203, q -0.00079, r 0.0029 rad/s (FRD) -> RFU [q, p, -r].
  const Vec3 last = thor.onboard_gyro_bias->bias_b.back();
  EXPECT_NEAR(last.x(), -0.00079, 1e-4);
  EXPECT_NEAR(last.y(), -0.0203, 1e-4);
  EXPECT_NEAR(last.z(), -0.0029, 1e-4);
}

// No command needs the reference trajectory: truth.csv is checked to exist but parsed only on
// request, and then only up to the end of the flight.
TEST_F(FlightLoaderTest, TruthIsParsedOnlyWhenAskedAndOnlyAsFarAsTheFlight) {
  const Flight lazy = LoadFlight(WriteYaml(kGood));
  EXPECT_TRUE(lazy.truth.empty());
  ASSERT_TRUE(lazy.truth_drift_b.has_value());  // the drifts are read either way
  EXPECT_NE(
      std::find(lazy.input_files.begin(), lazy.input_files.end(), (dir_ / "truth.csv").string()),
      lazy.input_files.end());
  const Flight all = LoadFlight(WriteYaml(kGood), {true});
  ASSERT_GT(all.truth.size(), 10u);
  EXPECT_GE(all.truth.back().t_ns, all.imu.back().t_ns);
  // With end_t_s: up to the first truth row at or after it.
  const Flight cut = LoadFlight(WriteYaml(std::string(kGood) + "end_t_s: 60.0\n"), {true});
  ASSERT_GE(cut.truth.size(), 2u);
  EXPECT_GE(cut.truth.back().t_ns, SecondsToNs(60.0));
  EXPECT_LT(cut.truth[cut.truth.size() - 2].t_ns, SecondsToNs(60.0));
  EXPECT_LT(cut.truth.size(), all.truth.size());
  // A broken truth file costs nothing unless it is read.
  std::ofstream(dir_ / "truth.csv") << "not,a,trajectory\n";
  EXPECT_NO_THROW(LoadFlight(WriteYaml(kGood)));
  EXPECT_THROW(LoadFlight(WriteYaml(kGood), {true}), InputError);
}

}  // namespace
}  // namespace driftlab::io
