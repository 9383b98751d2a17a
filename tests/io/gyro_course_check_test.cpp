// The gyro-unit check against the GNSS course: gain about 1 on simulated and real flights with
// the right unit, about 57.3 when the gyros are in deg/s, no verdict without turning.
#include "driftlab/io/gyro_course_check.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "cli_util.h"
#include "driftlab/core/input_error.h"
#include "driftlab/core/units.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab::io {
namespace {

Flight SimulatedTurns() {
  sim::Scenario sc = test::TwentyMinuteHeli(1.0);
  sc.imu.rate_hz = 20;
  sc.gnss.outlier_fraction = 0.0;
  return sim::ToFlight(sim::Simulate(sc, {}));
}

TEST(GyroCourseCheck, TheRightUnitGivesAGainOfAboutOne) {
  const Flight f = SimulatedTurns();
  const GyroCourseFit fit = FitGyroToGnssCourse(f.imu, f.gnss);
  EXPECT_TRUE(fit.conclusive);
  // Coordinated turns: the load factor undoes the bank of the body z axis.
  EXPECT_NEAR(fit.gain, 1.0, 0.02) << fit.gain_sigma;
  EXPECT_LT(fit.gain_sigma, 0.05);
  EXPECT_GT(units::RadToDeg(fit.course_change_rad), 180.0);
}

TEST(GyroCourseCheck, GyrosInDegPerSecondGiveAGainOfAbout57) {
  Flight f = SimulatedTurns();
  const double gain_rad = FitGyroToGnssCourse(f.imu, f.gnss).gain;
  for (ImuSample& s : f.imu) s.dtheta_b *= units::kRadToDeg;
  const GyroCourseFit fit = FitGyroToGnssCourse(f.imu, f.gnss);
  EXPECT_TRUE(fit.conclusive);
  EXPECT_NEAR(fit.gain, gain_rad * units::kRadToDeg, 1e-6 * units::kRadToDeg);
  EXPECT_GT(fit.gain, kGyroCourseDegPerSecGain);
}

TEST(GyroCourseCheck, AConstantGyroBiasGoesIntoTheOffsetNotTheGain) {
  Flight f = SimulatedTurns();
  const double gain = FitGyroToGnssCourse(f.imu, f.gnss).gain;
  const double bias_radps = units::DegToRad(0.5);  // a poor MEMS gyro, about the vertical
  for (size_t k = 1; k < f.imu.size(); ++k)
    f.imu[k].dtheta_b.z() += bias_radps * DtSeconds(f.imu[k - 1].t_ns, f.imu[k].t_ns);
  const GyroCourseFit fit = FitGyroToGnssCourse(f.imu, f.gnss);
  EXPECT_NEAR(fit.gain, gain, 0.02);
  // Clockwise about up: a positive z (counter-clockwise) bias is a negative offset.
  EXPECT_NEAR(fit.offset_radps, -bias_radps, 0.05 * bias_radps);
}

TEST(GyroCourseCheck, GnssFasterThanTheImuStillGivesAGainOfAboutOne) {
  sim::Scenario sc = test::TwentyMinuteHeli(10.0);
  sc.imu.rate_hz = 10;
  Flight f = sim::ToFlight(sim::Simulate(sc, {}));
  // Merge IMU pairs into 5 Hz increments: every other GNSS interval has no IMU sample ending in
  // it.
  std::vector<ImuSample> merged;
  for (size_t k = 1; k < f.imu.size(); k += 2) {
    ImuSample s = f.imu[k];
    s.dtheta_b += f.imu[k - 1].dtheta_b;
    s.dvel_b += f.imu[k - 1].dvel_b;
    merged.push_back(s);
  }
  const GyroCourseFit fit = FitGyroToGnssCourse(merged, f.gnss);
  EXPECT_TRUE(fit.conclusive);
  EXPECT_NEAR(fit.gain, 1.0, 0.03) << fit.gain_sigma;
}

TEST(GyroCourseCheck, AStraightFlightIsNotJudged) {
  sim::Scenario sc = test::HeliScenario();
  sc.profile = test::StraightProfile(600.0, 50.0);
  sc.imu.rate_hz = 20;
  const Flight f = sim::ToFlight(sim::Simulate(sc, {}));
  const GyroCourseFit fit = FitGyroToGnssCourse(f.imu, f.gnss);
  EXPECT_EQ(fit.turning_windows, 0) << "no turning window";
  EXPECT_FALSE(fit.conclusive) << fit.gain << " +/- " << fit.gain_sigma;
}

TEST(GyroCourseCheck, OneGentleTurnIsEnough) {
  // The bad-input corpus' good flight: one minute at 50 m/s with a 30 deg turn at 1 deg/s.
  const Flight f = LoadFlight(test::SourcePath("tests/data/bad_input/good/flight.yaml"));
  const GyroCourseFit fit = FitGyroToGnssCourse(f.imu, f.gnss);
  EXPECT_TRUE(fit.conclusive) << fit.turning_windows << " windows, "
                              << units::RadToDeg(fit.course_change_rad) << " deg";
  EXPECT_NEAR(fit.gain, 1.0, 0.05) << fit.gain_sigma;
}

TEST(GyroCourseCheck, TheLoaderRefusesWarnsOrSkipsByOption) {
  const std::string dir = test::SourcePath("tests/data/bad_input/imu_rates_gentle_in_deg_per_s");
  std::string yaml = test::ReadFileText(dir + "/flight.yaml");
  for (const char* f : {"file: imu.csv", "file: ../good/gnss.csv", "file: ../good/truth.csv"}) {
    const std::string key = f;
    yaml.replace(yaml.find(key), key.size(), "file: " + dir + "/" + key.substr(6));
  }
  test::TempDir tmp("gyro_unit_check");
  auto load = [&](const std::string& option) {
    std::string y = yaml;
    if (!option.empty())
      y.replace(y.find("axes: rfu}"), 10, "axes: rfu, gyro_unit_check: " + option + "}");
    const std::string path = tmp / "flight.yaml";
    std::ofstream(path) << y;
    return LoadFlight(path);
  };
  try {
    load("");
    ADD_FAILURE() << "a gentle deg/s flight loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("likely deg/s where rad/s is declared"), std::string::npos)
        << e.what();
  }
  const Flight warned = load("warn");
  ASSERT_EQ(warned.warnings.size(), 1u);
  EXPECT_NE(warned.warnings[0].find("the gyros turn 57"), std::string::npos) << warned.warnings[0];
  EXPECT_TRUE(load("off").warnings.empty());
}

TEST(GyroCourseCheck, TheBundledRealFlightsPass) {
  for (const char* c : {"configs/inertialnav_x8_testlog2.yaml", "configs/umn_thor_flight75.yaml"}) {
    const Flight f = LoadFlight(test::SourcePath(c));
    const GyroCourseFit fit = FitGyroToGnssCourse(f.imu, f.gnss);
    SCOPED_TRACE(c);
    std::printf("%s: gain %.3f +/- %.3f, offset %.4f deg/s, %d turning windows, %.0f deg\n", c,
                fit.gain, fit.gain_sigma, units::RadToDeg(fit.offset_radps), fit.turning_windows,
                units::RadToDeg(fit.course_change_rad));
    EXPECT_TRUE(fit.conclusive);
    // Measured: X-8 0.91 +/- 0.03 (aerobatics, wind), Thor 0.99 +/- 0.05.
    EXPECT_GT(fit.gain, 0.8) << fit.gain_sigma;
    EXPECT_LT(fit.gain, 1.2) << fit.gain_sigma;
    for (const std::string& w : f.warnings)
      EXPECT_EQ(w.find("GNSS course"), std::string::npos) << w;
  }
}

/// Issue 14: a 20-s straight log whose gyros were scaled by 5,700 ran to exit 0 with drifts
/// of -51 +/- 10 deg/h. Its course is steady, so the gain is not judged; the steady-course rate
/// (the Earth rate alone is 24 deg/s after the scaling) is no bias of any grade.
TEST(GyroCourseCheck, AScaledGyroLogOnAStraightFlightIsRefused) {
  const test::TempDir dir("gyro_scaled");
  const std::string good = test::SourcePath("tests/data/bad_input/good/");
  std::filesystem::copy_file(good + "flight.yaml", dir / "flight.yaml");
  for (const char* f : {"gnss.csv", "truth.csv"}) {  // the first 20 s (a straight line)
    std::ifstream in(good + f);
    std::ofstream out(dir / f);
    std::string line;
    while (std::getline(in, line))
      if (line[0] == 't' || std::atof(line.c_str()) <= 20.0) out << line << "\n";
  }
  std::ifstream in(good + "imu.csv");
  std::ofstream out(dir / "imu.csv");
  std::string line;
  std::getline(in, line);
  out << line << "\n";
  while (std::getline(in, line)) {
    double t, g[3], a[3];
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf", &t, &g[0], &g[1], &g[2],
                          &a[0], &a[1], &a[2]),
              7);
    if (t > 20.0) break;
    char buf[256];
    std::snprintf(buf, sizeof buf, "%.9f,%.12e,%.12e,%.12e,%.12e,%.12e,%.12e\n", t, 5700 * g[0],
                  5700 * g[1], 5700 * g[2], a[0], a[1], a[2]);
    out << buf;
  }
  out.close();
  try {
    LoadFlight(dir / "flight.yaml");
    ADD_FAILURE() << "a scaled gyro log loaded";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gyro unit check"), std::string::npos) << what;
    EXPECT_NE(what.find("imu.csv"), std::string::npos) << what;
  }
  // The unscaled log passes.
  EXPECT_NO_THROW(LoadFlight(good + "flight.yaml"));
}

}  // namespace
}  // namespace driftlab::io
