// Every reader: a known-good file, and each kind of bad row rejected with the right file:line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "driftlab/core/input_error.h"
#include "driftlab/core/units.h"
#include "driftlab/io/csv_reader.h"
#include "driftlab/io/gnss_reader.h"
#include "driftlab/io/imu_reader.h"
#include "driftlab/io/nav_io.h"
#include "test_util.h"

namespace driftlab::io {
namespace {

namespace fs = std::filesystem;

class ReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("driftlab_readers_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }
  /// The message of the InputError thrown by f, or "" if none.
  template <typename F>
  std::string ErrorOf(F f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

const std::string kImuHead = std::string(kImuIncrementsHeader) + "\n";
const std::string kRow0 = "0.00,0,0,0,0,0,0\n";
const std::string kRow1 = "0.01,1e-5,2e-5,3e-5,1e-3,2e-3,0.0981\n";
const std::string kRow2 = "0.02,1e-5,2e-5,3e-5,1e-3,2e-3,0.0981\n";

TEST_F(ReaderTest, ImuIncrementsKnownGood) {
  const std::string p = Write("imu.csv", kImuHead + kRow0 + kRow1 + kRow2);
  const ImuLog log = ReadImu(p, {});
  EXPECT_EQ(log.t_start_ns, 0);
  ASSERT_EQ(log.samples.size(), 2u);
  EXPECT_EQ(log.samples[0].t_ns, 10000000);
  EXPECT_DOUBLE_EQ(log.samples[1].dvel_b.z(), 0.0981);
}

TEST_F(ReaderTest, ImuRatesVariantDetectedByItsHeaderAndIntegrated) {
  const std::string p = Write(
      "imu.csv", std::string(kImuRatesHeader) + "\n0.0,0.1,0,0,0,0,9.8\n0.01,0.3,0,0,0,0,9.8\n");
  const ImuLog log = ReadImu(p, {});  // format: increments, header says rates
  ASSERT_EQ(log.samples.size(), 1u);
  EXPECT_NEAR(log.samples[0].dtheta_b.x(), 0.5 * (0.1 + 0.3) * 0.01, 1e-15);  // trapezoid
  EXPECT_NEAR(log.samples[0].dvel_b.z(), 0.098, 1e-15);
}

TEST_F(ReaderTest, FrdAxesAreRotatedToRfu) {
  const std::string p =
      Write("imu.csv", std::string(kImuRatesHeader) + "\n0.0,1,2,3,4,5,6\n0.01,1,2,3,4,5,6\n");
  ImuReadOptions o;
  o.axes = "frd";
  const ImuLog log = ReadImu(p, o);
  // x_rfu = y_frd, y_rfu = x_frd, z_rfu = -z_frd.
  EXPECT_TRUE(log.samples[0].dtheta_b.isApprox(Vec3(2, 1, -3) * 0.01));
  EXPECT_TRUE(log.samples[0].dvel_b.isApprox(Vec3(5, 4, -6) * 0.01));
}

TEST_F(ReaderTest, ImuBadRowsNameFileAndLine) {
  struct Case {
    std::string name, text, expect;
  };
  const std::vector<Case> cases = {
      {"empty", "", "empty file"},
      {"header_only", kImuHead, "header only"},
      {"missing_column", "t_s,dtheta_x_rad\n0,0\n", ":1: missing column 'dtheta_y_rad'"},
      {"wrong_header", "time,a,b\n0,0,0\n", ":1: unrecognised IMU header"},
      {"non_numeric", kImuHead + kRow0 + "0.01,abc,0,0,0,0,0\n",
       ":3: column 'dtheta_x_rad': expected a number, got 'abc'"},
      {"nan", kImuHead + kRow0 + "0.01,nan,0,0,0,0,0\n",
       ":3: column 'dtheta_x_rad': expected a finite number"},
      {"inf", kImuHead + kRow0 + kRow1 + "0.02,0,0,inf,0,0,0\n",
       ":4: column 'dtheta_z_rad': expected a finite number"},
      {"truncated", kImuHead + kRow0 + kRow1 + "0.02,1e-5,2e-5",
       ":4: expected 7 fields as in the header, found 3 (truncated last line?)"},
      {"duplicate", kImuHead + kRow0 + kRow1 + kRow1, ":4: duplicate timestamp"},
      {"decreasing", kImuHead + kRow0 + kRow2 + kRow1, ":4: time goes backwards"},
      {"gap", kImuHead + kRow0 + "5.0,0,0,0,0,0,0\n", ":3: gap of 5 s between IMU samples"},
      {"deg_per_s", std::string(kImuRatesHeader) + "\n0,0,0,0,0,0,9.8\n0.01,57.3,0,0,0,0,9.8\n",
       ":3: angular rate of 57.3 rad/s is implausible (limit 40 rad/s): likely deg/s"},
      {"blank_inside", kImuHead + kRow0 + "\n" + kRow1, ":3: blank line inside the data"},
  };
  for (const Case& c : cases) {
    const std::string p = Write(c.name + ".csv", c.text);
    const std::string msg = ErrorOf([&] { ReadImu(p, {}); });
    EXPECT_NE(msg.find(p), std::string::npos) << c.name << ": " << msg;
    EXPECT_NE(msg.find(c.expect), std::string::npos) << c.name << ": " << msg;
  }
}

TEST_F(ReaderTest, GnssKnownGoodWithAndWithoutSigmaColumns) {
  const std::string p = Write("gnss.csv", std::string(kGnssHeader) +
                                              "\n1.0,55.75,37.62,600,1,50,0,0.05,1.5\n"
                                              "1.1,55.75,37.62,600,1,50,0,,\n");
  GnssReadOptions o;
  o.latency_s = 0.7;
  o.sigma_v_mps = 0.2;
  const std::vector<GnssSample> g = ReadGnss(p, o);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].t_log_ns, 1000000000);
  EXPECT_EQ(g[0].t_ns, 300000000);  // time of validity = t_s - latency
  EXPECT_DOUBLE_EQ(g[0].sigma_v_mps, 0.05);
  EXPECT_DOUBLE_EQ(g[1].sigma_v_mps, 0.2);  // from the YAML where the file has none
  EXPECT_NEAR(g[0].lat_rad, units::DegToRad(55.75), 1e-15);
  EXPECT_TRUE(g[0].v_n.isApprox(Vec3(1, 50, 0)));
}

TEST_F(ReaderTest, GnssBadRows) {
  const std::string h = std::string(kGnssHeader) + "\n";
  const std::string ok = "1.0,55.75,37.62,600,1,50,0,0.05,1.5\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {h + ok + "1.0,55.75,37.62,600,1,50,0,0.05,1.5\n", ":3: duplicate timestamp"},
      {h + ok + "0.5,55.75,37.62,600,1,50,0,0.05,1.5\n", ":3: time goes backwards"},
      {h + ok + "1.1,95,37.62,600,1,50,0,0.05,1.5\n", ":3: lat_deg 95 outside [-90, 90]"},
      {h + ok + "1.1,55.75,37.62,600,1,5000,0,0.05,1.5\n", ":3: speed 5000 m/s is implausible"},
      {h + ok + "1.1,55.75,37.62,600,1,50,0,-1,1.5\n", ":3: sigma_v_mps -1 outside (0, 100] m/s"},
      // Finite but absurd: it used to overflow the filter into a NaN estimate (issue 11).
      {h + ok + "1.1,55.75,37.62,600,1,50,0,1e155,1.5\n", ":3: sigma_v_mps 1e+155 outside"},
      {h + ok + "1.1,55.75,37.62,600,1,50,0,0.05,1e300\n", ":3: sigma_pos_m 1e+300 outside"},
      {h + ok + "1e300,55.75,37.62,600,1,50,0,0.05,1.5\n", ":3: column 't_s': 1e+300 s is outside"},
      {"t_s,lat_deg\n1,2\n", ":1: missing column 'lon_deg'"},
      {h, "header only"},
  };
  int i = 0;
  for (const auto& [text, expect] : cases) {
    const std::string p = Write("g" + std::to_string(i++) + ".csv", text);
    const std::string msg = ErrorOf([&] { ReadGnss(p, {}); });
    EXPECT_NE(msg.find(p), std::string::npos) << msg;
    EXPECT_NE(msg.find(expect), std::string::npos) << expect << " <- " << msg;
  }
}

TEST_F(ReaderTest, NavRoundTrip) {
  std::vector<NavState> nav;
  for (int k = 0; k < 3; ++k)
    nav.push_back(MakeNavState(k * 100000000LL, 0.97 + 1e-6 * k, 0.65, 600.0 + k,
                               Vec3(1.0, 50.0, -0.5), {0.01 * k, -0.02, 1.0 + 0.1 * k}));
  const std::string p = (dir_ / "nav.csv").string();
  WriteNav(p, nav);
  const std::vector<NavState> back = ReadNav(p);
  ASSERT_EQ(back.size(), nav.size());
  for (size_t k = 0; k < nav.size(); ++k) {
    EXPECT_EQ(back[k].t_ns, nav[k].t_ns);
    EXPECT_LT(test::HorizontalErrorM(back[k], nav[k]), 1e-3);
    EXPECT_LT(test::AttitudeErrorRad(back[k], nav[k]), 1e-8);
  }
  const std::string bad =
      Write("bad_nav.csv", std::string(kNavHeader) + "\n0,95,0,0,0,0,0,0,0,0\n");
  EXPECT_NE(ErrorOf([&] { ReadNav(bad); }).find(bad + ":2: lat_deg outside"), std::string::npos);
}

TEST_F(ReaderTest, BundledDatasetsReadCleanly) {
  ImuReadOptions x8;
  x8.format = "inertialnav_x8";
  const ImuLog a = ReadImu(test::SourcePath("datasets/inertialnav-x8-testlog2/imu.csv"), x8);
  EXPECT_EQ(a.samples.size(), 30649u);
  GnssReadOptions gx8;
  gx8.format = "inertialnav_x8";
  const auto ga = ReadGnss(test::SourcePath("datasets/inertialnav-x8-testlog2/gps.csv"), gx8);
  EXPECT_EQ(ga.size(), 3050u);
  // Down velocity becomes up: the README's sign check (corr with d(alt)/dt is -0.987).
  ImuReadOptions thor;
  thor.format = "umn_thor";
  const ImuLog b = ReadImu(test::SourcePath("datasets/umn-thor-flight75/imu.csv"), thor);
  EXPECT_EQ(b.samples.size(), 34810u);  // the all-zero first frame is skipped
  GnssReadOptions gth;
  gth.format = "umn_thor";
  const auto gb = ReadGnss(test::SourcePath("datasets/umn-thor-flight75/gps.csv"), gth);
  EXPECT_EQ(gb.size(), 673u);  // the row with 0 satellites is skipped
}

}  // namespace
}  // namespace driftlab::io
