// End to end through the real CLI: compare on the helicopter hour and on the real flights,
// the report in a real browser, batch against single runs, and no partial folder on failure.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_util.h"
#include "test_util.h"

namespace driftlab {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using test::RunCli;
using test::TempDir;

Json ReadJson(const std::string& path) { return Json::parse(test::ReadFile(path)); }

bool AllFinite(const Json& j) {
  if (j.is_number()) return std::isfinite(j.get<double>());
  if (j.is_object() || j.is_array()) {
    for (const auto& e : j)
      if (!AllFinite(e)) return false;
  }
  return true;
}

TEST(CompareCli, HelicopterHourEveryMethodMeetsItsBoundsAndCutsTheVelocityError) {
  TempDir tmp("cmp_heli");
  ASSERT_EQ(RunCli("simulate " + test::SourcePath("configs/scenarios/heli_moscow_60min.yaml") +
                   " --out " + (tmp / "heli"))
                .exit_code,
            0);
  const auto r =
      RunCli("compare " + (tmp / "heli/flight.yaml") + " --out " + (tmp / "out") + " --no-figures");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("[1/7]"), std::string::npos) << "progress on stderr";
  const Json s = ReadJson(tmp / "out/summary.json");
  EXPECT_EQ(s["flight"], "heli_moscow_60min");
  EXPECT_NEAR(s["duration_s"].get<double>(), 3600.0, 1e-6);
  const Json& before = s["velocity_error"]["before"];
  // Bounds of each method's issue on this scenario: {x, y, z (or none)}.
  const std::map<std::string, std::vector<double>> bounds = {
      {"kalman", {0.1, 0.1, 0.3}}, {"compensation", {0.2, 0.2}}, {"smoother", {0.05, 0.05, 0.2}}};
  for (const auto& [method, b] : bounds) {
    SCOPED_TRACE(method);
    ASSERT_TRUE(s["methods"].contains(method));
    const Json& m = s["methods"][method];
    for (size_t i = 0; i < 3; ++i) {
      if (i < b.size()) {
        EXPECT_LT(std::abs(m["error_deg_per_h"][i].get<double>()), b[i]) << "axis " << i;
      } else {
        EXPECT_TRUE(m["drift_deg_per_h"][i].is_null()) << "z is not estimated: null, not zero";
      }
    }
    EXPECT_TRUE(m.contains("transient_s"));
    EXPECT_GT(m["wall_s"].get<double>(), 0.0);
    const Json& after = s["velocity_error"]["after"][method];
    EXPECT_GT(before["rms_e_mps"].get<double>(), 5.0 * after["rms_e_mps"].get<double>());
    EXPECT_GT(before["rms_n_mps"].get<double>(), 5.0 * after["rms_n_mps"].get<double>());
    EXPECT_TRUE(fs::exists(tmp / ("out/drift_" + method + ".csv")));
  }
  // velocity_error.csv: one time column, before and after per method.
  std::ifstream ve(tmp / "out/velocity_error.csv");
  std::string header;
  std::getline(ve, header);
  EXPECT_EQ(header,
            "t_s,dv_e_before_mps,dv_n_before_mps,dv_e_after_kalman_mps,dv_n_after_kalman_mps,"
            "dv_e_after_compensation_mps,dv_n_after_compensation_mps,dv_e_after_smoother_mps,"
            "dv_n_after_smoother_mps");
  EXPECT_TRUE(fs::exists(tmp / "out/config.yaml"));
}

TEST(CompareCli, RealFlightsCompleteWithEveryFileAndFiniteNumbers) {
  for (const char* c : {"configs/inertialnav_x8_testlog2.yaml", "configs/umn_thor_flight75.yaml"}) {
    SCOPED_TRACE(c);
    TempDir tmp("cmp_real");
    const auto r =
        RunCli(std::string("compare ") + test::SourcePath(c) + " --out " + (tmp / "out"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Json s = ReadJson(tmp / "out/summary.json");
    EXPECT_TRUE(AllFinite(s));
    for (const char* m : {"kalman", "compensation", "smoother"}) {
      EXPECT_TRUE(s["methods"].contains(m)) << m;
      for (const char* f : {"drift_%s.csv", "drift_%s.png", "velocity_%s.png"}) {
        char name[64];
        std::snprintf(name, sizeof name, f, m);
        EXPECT_TRUE(fs::exists(tmp / ("out/" + std::string(name)))) << name;
      }
      // Finite velocity errors after each correction.
      EXPECT_TRUE(s["velocity_error"]["after"][m]["rms_e_mps"].is_number()) << m;
    }
    for (const char* f : {"report.html", "velocity_error.csv", "config.yaml"})
      EXPECT_TRUE(fs::exists(tmp / ("out/" + std::string(f)))) << f;
    if (std::string(c).find("thor") != std::string::npos) {
      EXPECT_TRUE(s.contains("onboard_gyro_bias"));  // the onboard EKF as a reference
      EXPECT_TRUE(fs::exists(tmp / "out/onboard_gyro_bias.csv"));
    }
    // Issue 14: no truth, so the held-out GNSS validation runs; every method has a verdict, and
    // each is ok or says why not; where ok, its sigma is within 2x of its fold spread.
    ASSERT_EQ(s["validation"]["method"], "heldout");
    const Json& rows = s["validation"]["heldout"];
    EXPECT_TRUE(rows.contains("raw"));
    EXPECT_TRUE(rows.contains("static"));
    if (std::string(c).find("thor") != std::string::npos) {
      EXPECT_TRUE(rows.contains("onboard"));
    }
    // A method with no held-out score (it gave no estimate) is "not scored" in the table, not
    // "not significantly worse than the best".
    for (const auto& [name, h] : rows.items()) {
      if (!h["rms_h_mps"].is_null()) continue;
      const size_t at = r.output.find("\n  " + name + " ");
      ASSERT_NE(at, std::string::npos) << name << "\n" << r.output;
      const std::string line = r.output.substr(at + 1, r.output.find('\n', at + 1) - at - 1);
      EXPECT_NE(line.find("not scored (no estimate)"), std::string::npos) << line;
    }
    EXPECT_TRUE(fs::exists(tmp / "out/heldout.csv"));
    EXPECT_TRUE(fs::exists(tmp / "out/heldout.png"));
    EXPECT_LT(rows["kalman"]["rms_h_mps"].get<double>(), rows["raw"]["rms_h_mps"].get<double>());
    for (const auto& [name, m] : s["methods"].items()) {
      const std::string verdict = m["verdict"];
      std::printf("%s %s: %s\n", c, name.c_str(), verdict.c_str());
      for (const auto& why : m["verdict_reasons"]) std::printf("    %s\n", why.dump().c_str());
      EXPECT_TRUE(verdict == "ok" || verdict == "doubtful" || verdict == "failed") << verdict;
      if (verdict != "ok") {
        EXPECT_FALSE(m["verdict_reasons"].empty()) << name;
      }
      if (verdict == "failed") {
        for (const auto& d : m["drift_deg_per_h"]) EXPECT_TRUE(d.is_null()) << name;
      }
      // No reported sigma is one the held-out folds contradict (more than 2x smaller than
      // their spread): where they do, the spread is reported.
      if (rows.contains(name) && name != "static")
        for (int i = 0; i < 3; ++i) {
          const Json& sig = m["sigma_deg_per_h"][i];
          const Json& jk = rows[name]["jackknife_sigma_deg_per_h"][i];
          if (sig.is_null() || jk.is_null()) continue;
          EXPECT_GE(sig.get<double>() * (1.0 + 1e-9), jk.get<double>() / 2.0) << name << " " << i;
        }
      if (verdict != "ok" || !rows.contains(name)) continue;
      for (int i = 0; i < 3; ++i) {
        const Json& sig = m["sigma_deg_per_h"][i];
        const Json& jk = rows[name]["jackknife_sigma_deg_per_h"][i];
        if (sig.is_null() || jk.is_null()) continue;
        EXPECT_LE(jk.get<double>(), 2.0 * sig.get<double>()) << name << " axis " << i;
        EXPECT_GE(jk.get<double>(), 0.5 * sig.get<double>()) << name << " axis " << i;
      }
    }
  }
}

/// Render report.html in headless Chromium and check that the figures loaded: the page has
/// the red/blue curves of the figures, which the table alone does not have.
TEST(CompareCli, ReportOpensInARealBrowserWithItsImages) {
  const char* chromium = nullptr;
  for (const char* c : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (fs::exists(c)) chromium = c;
  ASSERT_NE(chromium, nullptr) << "chromium is installed by tools/install_deps.sh --with-browser";
  TempDir tmp("cmp_browser");
  ASSERT_EQ(RunCli("compare " + test::SourcePath("configs/heli_demo_30min.yaml") + " --out " +
                   (tmp / "out") + " --methods kalman,compensation")
                .exit_code,
            0);
  const std::string shot = tmp / "shot.png";
  const std::string cmd =
      std::string(chromium) +
      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
      " --disable-background-networking --disable-component-update --disable-sync"
      " --hide-scrollbars --user-data-dir=" +
      (tmp / "profile") + " --window-size=1100,2400 --screenshot=" + shot + " file://" +
      (tmp / "out/report.html") + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  ASSERT_TRUE(fs::exists(shot));
  // Count coloured pixels with Debian's python (numpy + matplotlib are test dependencies).
  const std::string count = tmp / "count.txt";
  const std::string py =
      "/usr/bin/python3 -c \"import matplotlib.image as m,numpy as n;"
      "a=m.imread('" +
      shot +
      "')[:,:,:3];"
      "c=((a.max(2)-a.min(2))>0.3).sum();"
      "print(int(c), a.shape[0]*a.shape[1], float(a.std()))\" > " +
      count;
  ASSERT_EQ(std::system(py.c_str()), 0);
  long coloured = 0, total = 0;
  double std_dev = 0.0;
  std::ifstream(count) >> coloured >> total >> std_dev;
  EXPECT_GT(std_dev, 0.05) << "blank screenshot";
  EXPECT_GT(coloured, 2000) << "no coloured figure pixels: the images did not load";
}

std::vector<std::string> RowsWithoutWallTime(const std::string& csv) {
  std::vector<std::string> rows;
  std::istringstream in(test::ReadFile(csv));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) rows.push_back(line.substr(0, line.rfind(',')));
  return rows;
}

TEST(CompareCli, BatchWithTwoJobsGivesTheRowsOfSingleRuns) {
  TempDir tmp("batch");
  std::ofstream(tmp / "scenario.yaml") << test::kShortScenario;
  std::string manifest = "flights:\n";
  for (int i = 1; i <= 3; ++i) {
    const std::string d = tmp / ("f" + std::to_string(i));
    ASSERT_EQ(RunCli("simulate " + (tmp / "scenario.yaml") + " --seed " + std::to_string(i) +
                     " --out " + d)
                  .exit_code,
              0);
    // Distinct names: each flight gets its own folder.
    std::string y = test::ReadFile(d + "/flight.yaml");
    y.replace(y.find("name: short"), 11, "name: short" + std::to_string(i));
    std::ofstream(d + "/flight.yaml") << y;
    manifest += "  - f" + std::to_string(i) + "/flight.yaml\n";
    std::ofstream(tmp / ("single" + std::to_string(i) + ".yaml"))
        << "flights: [f" << i << "/flight.yaml]\n";
  }
  std::ofstream(tmp / "manifest.yaml") << manifest;
  const auto r =
      RunCli("batch " + (tmp / "manifest.yaml") + " --jobs 2 --no-figures --out " + (tmp / "b2"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<std::string> singles;
  for (int i = 1; i <= 3; ++i) {
    const std::string out = tmp / ("s" + std::to_string(i));
    ASSERT_EQ(RunCli("batch " + (tmp / ("single" + std::to_string(i) + ".yaml")) +
                     " --no-figures --out " + out)
                  .exit_code,
              0);
    for (const auto& row : RowsWithoutWallTime(out + "/results.csv")) singles.push_back(row);
  }
  const auto rows = RowsWithoutWallTime(tmp / "b2/results.csv");
  EXPECT_EQ(rows.size(), 9u);  // 3 flights x 3 methods
  EXPECT_EQ(rows, singles);
  for (int i = 1; i <= 3; ++i)
    EXPECT_TRUE(fs::exists(tmp / ("b2/short" + std::to_string(i) + "/summary.json")));
}

TEST(CompareCli, AFailedRunLeavesNoPartialOutputFolder) {
  TempDir tmp("cmp_fail");
  const std::string d = tmp / "f";
  ASSERT_EQ(RunCli("simulate " + test::SourcePath("configs/scenarios/heli_demo_30min.yaml") +
                   " --out " + d)
                .exit_code,
            0);
  // A bad row in the middle of the IMU log.
  std::string imu = test::ReadFile(d + "/imu.csv");
  size_t pos = 0;
  for (int line = 0; line < 40000; ++line) pos = imu.find('\n', pos) + 1;
  const size_t comma = imu.find(',', pos);
  imu.replace(comma + 1, imu.find(',', comma + 1) - comma - 1, "nan");
  std::ofstream(d + "/imu.csv") << imu;
  const auto r = RunCli("compare " + d + "/flight.yaml --out " + (tmp / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(
      r.output.find("imu.csv:40001: column 'dtheta_x_rad': expected a finite number, got 'nan'"),
      std::string::npos)
      << r.output;
  for (const auto& e : fs::directory_iterator(tmp.path()))
    EXPECT_EQ(e.path().filename().string().find("out"), std::string::npos) << e.path();
}

}  // namespace
}  // namespace driftlab

namespace driftlab {
namespace {

TEST(CompareCli, TenHourFlightRunsThroughCompare) {
  TempDir tmp("cmp_10h");
  std::string y = test::ReadFile(test::SourcePath("configs/scenarios/heli_moscow_60min.yaml"));
  y.replace(y.find("rate_hz: 100"), 12, "rate_hz: 10");
  y.replace(y.find("rate_hz: 10\n  sigma_v_mps"), 11, "rate_hz: 1");
  const size_t seg = y.find("segments:\n") + 10;
  const std::string hour = y.substr(seg);
  for (int h = 1; h < 10; ++h) y += hour;
  std::ofstream(tmp / "s.yaml") << y;
  ASSERT_EQ(RunCli("simulate " + (tmp / "s.yaml") + " --out " + (tmp / "f")).exit_code, 0);
  const auto r =
      RunCli("compare " + (tmp / "f/flight.yaml") + " --no-figures --out " + (tmp / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json s = ReadJson(tmp / "out/summary.json");
  EXPECT_NEAR(s["duration_s"].get<double>(), 36000.0, 1e-6);
  EXPECT_TRUE(AllFinite(s));
  for (const char* m : {"kalman", "compensation", "smoother"}) {
    SCOPED_TRACE(m);
    const Json& after = s["velocity_error"]["after"][m];
    EXPECT_LT(after["rms_e_mps"].get<double>(),
              s["velocity_error"]["before"]["rms_e_mps"].get<double>());
  }
}

TEST(CompareCli, StrictExitsThreeWhenAVerdictIsNotOk) {
  TempDir tmp("cmp_strict");
  const std::string good = test::SourcePath("tests/data/bad_input/good/flight.yaml");
  // The static method on a flight without a stationary segment: failed, with the reason.
  auto r = RunCli("compare " + good + " --methods kalman,static --no-figures --strict --out " +
                  (tmp / "a"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("--strict: 1 method(s) not ok: static"), std::string::npos) << r.output;
  const Json s = ReadJson(tmp / "a/summary.json");  // written anyway
  EXPECT_EQ(s["methods"]["static"]["verdict"], "failed");
  EXPECT_FALSE(s["methods"]["static"]["verdict_reasons"].empty());
  EXPECT_EQ(s["methods"]["kalman"]["verdict"], "ok") << s["methods"]["kalman"]["verdict_reasons"];
  EXPECT_TRUE(s["validation"]["method"].is_null());  // the flight has truth: auto is none
  // Without --strict the same run exits 0; with only ok methods --strict exits 0.
  EXPECT_EQ(RunCli("compare " + good + " --methods kalman,static --no-figures --out " + (tmp / "b"))
                .exit_code,
            0);
  r = RunCli("compare " + good + " --methods kalman --no-figures --strict --out " + (tmp / "c"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // `estimate` gives the verdict from the method's own statistics too.
  r = RunCli("estimate " + good + " --method static --out " + (tmp / "d"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("verdict: failed"), std::string::npos) << r.output;
  const Json e = ReadJson(tmp / "d/summary.json");
  EXPECT_EQ(e["methods"]["static"]["verdict"], "failed");
  EXPECT_TRUE(e["methods"]["static"]["drift_deg_per_h"][0].is_null());
}

}  // namespace
}  // namespace driftlab
