// The flight model declared once (issue 12): precedence and sources of every value, the note on
// what was assumed, the lever arm, the mounting rotation and both IMU time conventions.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_util.h"
#include "driftlab/core/format.h"
#include "driftlab/core/input_error.h"
#include "driftlab/core/units.h"
#include "driftlab/estimators/kalman_estimator.h"
#include "driftlab/ins/free_inertial.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/method_options.h"
#include "driftlab/io/simulation_files.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

namespace fs = std::filesystem;

/// The corpus' good 60-s flight copied into a folder of its own, its YAML with `extra` appended
/// (and `imu_extra` inserted into its imu: mapping).
std::string GoodFlight(const test::TempDir& dir, const std::string& extra,
                       const std::string& imu_extra = "") {
  const fs::path good = test::SourcePath("tests/data/bad_input/good");
  for (const char* f : {"imu.csv", "gnss.csv", "truth.csv"})
    fs::copy_file(good / f, dir.path() / f, fs::copy_options::overwrite_existing);
  std::string y = test::ReadFile((good / "flight.yaml").string());
  if (!imu_extra.empty()) y.replace(y.find("axes: rfu}"), 10, "axes: rfu, " + imu_extra + "}");
  const std::string path = dir / "flight.yaml";
  std::ofstream(path) << y << extra;
  return path;
}

TEST(FlightModel, PrecedenceIsMethodThenImuThenGradeThenDefault) {
  test::TempDir dir("model_precedence");
  const std::string path =
      GoodFlight(dir, "initial_extra: 0\n", "grade: mems, arw_deg_per_sqrt_h: 0.25");
  // initial_extra is not a key: the loader must say so (strictness kept).
  EXPECT_THROW(io::LoadFlightSetup(path), InputError);
  const std::string ok = GoodFlight(dir, "kalman: {drift_sigma_deg_per_h: 300}\n",
                                    "grade: mems, arw_deg_per_sqrt_h: 0.25");
  const io::FlightSetup s = io::LoadFlightSetup(ok);
  const FlightModel& m = s.flight.model;
  const ImuGradePreset* mems = FindImuGrade("mems");
  ASSERT_NE(mems, nullptr);
  EXPECT_EQ(m.grade, "mems");
  EXPECT_DOUBLE_EQ(m.arw_deg_per_sqrt_h, 0.25);
  EXPECT_EQ(m.SourceOf("imu.arw_deg_per_sqrt_h"), "imu");
  EXPECT_DOUBLE_EQ(m.vrw_mps_per_sqrt_h, mems->vrw_mps_per_sqrt_h);
  EXPECT_EQ(m.SourceOf("imu.vrw_mps_per_sqrt_h"), "grade");
  EXPECT_EQ(m.SourceOf("initial.heading_sigma_deg"), "default");
  // Every method starts from the same model; its own section overrides.
  EXPECT_DOUBLE_EQ(s.kalman.arw_deg_per_sqrt_h, 0.25);
  EXPECT_DOUBLE_EQ(s.smoother.arw_deg_per_sqrt_h, 0.25);
  EXPECT_DOUBLE_EQ(s.kalman.drift_sigma_deg_per_h, 300.0);
  EXPECT_EQ(m.SourceOf("kalman.drift_sigma_deg_per_h"), "kalman");
  EXPECT_DOUBLE_EQ(s.smoother.prior_drift_sigma_deg_per_h, mems->drift_sigma_deg_per_h);
  EXPECT_EQ(m.SourceOf("smoother.prior_drift_sigma_deg_per_h"), "grade");
  EXPECT_EQ(m.SourceOf("kalman.arw_deg_per_sqrt_h"), "imu");
  EXPECT_DOUBLE_EQ(s.kalman.heading_sigma_deg, s.smoother.prior_heading_sigma_deg);
  ASSERT_EQ(m.notes.size(), 2u);
  EXPECT_EQ(m.notes[0].find("initial: no uncertainty given"), 0u) << m.notes[0];
  // The method's own value holds for it only, and the user is told which one the others use.
  EXPECT_EQ(m.notes[1],
            "kalman.drift_sigma_deg_per_h: 300 for kalman only; the flight model's "
            "imu.drift_sigma_deg_per_h is " +
                Format("%g", mems->drift_sigma_deg_per_h) +
                " and the other methods use it (declare it there to use it in all)");
  // A method's value equal to the model's is no override: no note.
  const std::string same = GoodFlight(dir, "kalman: {arw_deg_per_sqrt_h: 0.25}\n",
                                      "grade: mems, arw_deg_per_sqrt_h: 0.25");
  EXPECT_EQ(io::LoadFlightSetup(same).flight.model.notes.size(), 1u);
}

TEST(FlightModel, AFlightThatStatesNoSensorGetsANoteNamingTheAssumedGrade) {
  test::TempDir dir("model_note");
  const std::string path = GoodFlight(dir, "");
  const auto r = test::RunCli("estimate " + path + " --method kalman --out " + (dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("note: imu: no grade and no noise given: assumed imu.grade: tactical"),
            std::string::npos)
      << r.output;
  const auto j = nlohmann::json::parse(test::ReadFile(dir / "out/summary.json"));
  EXPECT_EQ(j["model"]["grade"], "tactical");
  EXPECT_EQ(j["model"]["values"]["kalman.arw_deg_per_sqrt_h"]["source"], "default");
  EXPECT_DOUBLE_EQ(j["model"]["values"]["kalman.arw_deg_per_sqrt_h"]["value"].get<double>(),
                   FindImuGrade("tactical")->arw_deg_per_sqrt_h);
  ASSERT_GE(j["model"]["notes"].size(), 1u);
  EXPECT_NE(j["model"]["notes"][0].get<std::string>().find("tactical"), std::string::npos);
  // Declared: no note about the sensor.
  test::TempDir dir2("model_note2");
  const std::string declared = GoodFlight(dir2, "", "grade: navigation");
  const auto r2 = test::RunCli("estimate " + declared + " --method kalman --out " + (dir2 / "out"));
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_EQ(r2.output.find("no grade and no noise given"), std::string::npos) << r2.output;
}

std::string Emit(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return e.c_str();
}

TEST(FlightModel, ConfigYamlIsTheFullEffectiveConfigurationAndLoadsBack) {
  test::TempDir dir("model_config");
  const std::string path =
      GoodFlight(dir,
                 "kalman: {drift_sigma_deg_per_h: 300, gate_chi2: 16}\n"
                 "compensation: {k1_per_s: 0.2, manoeuvre: {enabled: false}}\n",
                 "grade: industrial");
  const auto r = test::RunCli("compare " + path + " --methods kalman,compensation --no-figures " +
                              "--out " + (dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string config = test::ReadFile(dir / "out/config.yaml");
  // Every default is written: keys the flight file never named.
  for (const char* key : {"max_gate_lockout_s", "hold_tau_s", "robust_loss_scale",
                          "initial_trust_region_radius", "position_sigma_m", "lever_arm_b_m"})
    EXPECT_NE(config.find(key), std::string::npos) << key;
  const io::FlightSetup a = io::LoadFlightSetup(path);
  const io::FlightSetup b = io::LoadFlightSetup(dir / "out/config.yaml");
  EXPECT_EQ(Emit(io::KalmanOptionsYaml(a.kalman)), Emit(io::KalmanOptionsYaml(b.kalman)));
  EXPECT_EQ(Emit(io::CompensationOptionsYaml(a.compensation)),
            Emit(io::CompensationOptionsYaml(b.compensation)));
  EXPECT_EQ(Emit(io::SmootherOptionsYaml(a.smoother)), Emit(io::SmootherOptionsYaml(b.smoother)));
  EXPECT_DOUBLE_EQ(b.kalman.drift_sigma_deg_per_h, 300.0);
  EXPECT_DOUBLE_EQ(b.smoother.prior_drift_sigma_deg_per_h,
                   FindImuGrade("industrial")->drift_sigma_deg_per_h);
  EXPECT_EQ(a.flight.imu.size(), b.flight.imu.size());
  EXPECT_EQ(a.flight.initial.t_ns, b.flight.initial.t_ns);
}

/// 20 minutes of the helicopter flight with the GNSS antenna `arm_b_m` from the IMU.
test::OptFlight HeliWithLeverArm(const Vec3& arm_b_m) {
  sim::Scenario sc = test::TwentyMinuteHeli(10.0);
  sc.gnss.lever_arm_b_m = arm_b_m;
  return sim::ToFlight(sim::Simulate(sc, {7}));
}

TEST(FlightModel, ADeclaredLeverArmLeavesTheDriftsAsWithoutOneAndAnUndeclaredOneBiasesThem) {
  const Vec3 arm(1.2, 1.6, 0.0);  // 2 m, right and forward of the IMU
  const test::OptFlight none = HeliWithLeverArm(Vec3::Zero());
  const test::OptFlight declared = HeliWithLeverArm(arm);
  ASSERT_TRUE(declared.model.lever_arm_b_m.isApprox(arm));
  test::OptFlight undeclared = declared;
  undeclared.model.lever_arm_b_m = Vec3::Zero();
  const DriftEstimate e0 = KalmanEstimator(none.kalman).Run(none);
  const DriftEstimate ed = KalmanEstimator(declared.kalman).Run(declared);
  const DriftEstimate eu = KalmanEstimator(undeclared.kalman).Run(undeclared);
  const double k = units::kRadPerSecToDegPerHour;
  double worst_undeclared_in_sigmas = 0.0;
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE("axis " + std::to_string(i));
    EXPECT_LT(std::abs(ed.drift_b(i) - e0.drift_b(i)), e0.sigma_b(i))
        << "declared " << ed.drift_b(i) * k << " vs none " << e0.drift_b(i) * k << " deg/h";
    worst_undeclared_in_sigmas = std::max(worst_undeclared_in_sigmas,
                                          std::abs(eu.drift_b(i) - e0.drift_b(i)) / e0.sigma_b(i));
  }
  std::printf(
      "lever arm 2 m: declared - none [%.4f %.4f %.4f] deg/h, undeclared - none [%.4f "
      "%.4f %.4f] deg/h, sigma [%.4f %.4f %.4f]\n",
      (ed.drift_b - e0.drift_b).x() * k, (ed.drift_b - e0.drift_b).y() * k,
      (ed.drift_b - e0.drift_b).z() * k, (eu.drift_b - e0.drift_b).x() * k,
      (eu.drift_b - e0.drift_b).y() * k, (eu.drift_b - e0.drift_b).z() * k, e0.sigma_b.x() * k,
      e0.sigma_b.y() * k, e0.sigma_b.z() * k);
  // The bias an undeclared arm causes: several sigmas on at least one axis (measured: z 0.82
  // deg/h off, 18 sigma; the declared arm moves the drifts by 1e-4 deg/h).
  EXPECT_GT(worst_undeclared_in_sigmas, 5.0);
}

TEST(FlightModel, TheMountingRotationTurnsTheSensorAxesIntoTheBody) {
  test::TempDir dir("model_mounting");
  const Flight plain = io::LoadFlight(GoodFlight(dir, ""));
  const Flight turned = io::LoadFlight(GoodFlight(dir, "", "mounting_deg: [0, 0, 90]"));
  ASSERT_EQ(plain.imu.size(), turned.imu.size());
  // The rotation is DcmFromEuler(roll, pitch, yaw) of the sensor axes in the body axes.
  const Mat3 C = DcmFromEuler({0.0, 0.0, units::DegToRad(90.0)});
  for (size_t k = 0; k < plain.imu.size(); k += 97) {
    EXPECT_TRUE(turned.imu[k].dtheta_b.isApprox(C * plain.imu[k].dtheta_b, 1e-12));
    EXPECT_TRUE(turned.imu[k].dvel_b.isApprox(C * plain.imu[k].dvel_b, 1e-12));
  }
}

/// A perfect-sensor helicopter flight through the files; `drop_opener` removes imu.csv's first
/// row (the one that only opens the log), so the first row left is the increment over
/// (initial.t_s, t_1]: the other IMU time convention.
Flight PerfectFlightFromFiles(const test::TempDir& dir, bool drop_opener) {
  sim::Scenario sc = test::HeliScenario();
  sc.imu = sim::ImuErrorModel{};
  sc.imu.rate_hz = 100;
  sc.gnss.sigma_v_mps = 1e-6;
  sc.gnss.sigma_pos_m = 1e-6;
  io::WriteSimulation(sim::Simulate(sc, {}), dir.path().string());
  if (drop_opener) {
    const std::string imu = test::ReadFile(dir / "imu.csv");
    const size_t header_end = imu.find('\n') + 1;
    const size_t first_end = imu.find('\n', header_end) + 1;
    std::ofstream(dir / "imu.csv") << imu.substr(0, header_end) << imu.substr(first_end);
  }
  return io::LoadFlight(dir / "flight.yaml");
}

TEST(FlightModel, BothImuTimeConventionsCloseThePerfectSensorRoundTrip) {
  test::TempDir a("model_time_opener"), b("model_time_increment");
  const Flight opener = PerfectFlightFromFiles(a, false);
  const Flight increment = PerfectFlightFromFiles(b, true);
  // The same flight either way: same start, same increments.
  EXPECT_EQ(opener.initial.t_ns, increment.initial.t_ns);
  ASSERT_EQ(opener.imu.size(), increment.imu.size());
  EXPECT_EQ(opener.imu.front().t_ns, increment.imu.front().t_ns);
  EXPECT_TRUE(opener.imu.front().dtheta_b.isApprox(increment.imu.front().dtheta_b, 1e-15));
  bool noted = false;
  for (const std::string& n : increment.model.notes)
    noted = noted || n.find("is the increment from initial.t_s") != std::string::npos;
  EXPECT_TRUE(noted);
  const FreeInertialResult r = RunFreeInertial(increment, Vec3::Zero());
  const test::NavErrors err = test::MaxNavErrors(r.nav, increment.truth);
  const double max_pos = err.max_pos_m, max_att = err.max_att_rad;
  std::printf(
      "first row as the increment from initial.t_s, 60 min: %.3g m, %.3g arcsec, %.2e m/s\n",
      max_pos, max_att / units::kArcsecToRad, std::max(r.stats.max_e_mps, r.stats.max_n_mps));
  // Centimetres, 1e-5 m/s, sub-arcsecond after the hour (measured 1.3 mm, 6e-6 m/s, 3e-4").
  EXPECT_LT(max_pos, 0.05);
  EXPECT_LT(max_att, 1.0 * units::kArcsecToRad);
  EXPECT_LT(std::max(r.stats.max_e_mps, r.stats.max_n_mps), 1e-5);
  // An initial state longer before the log than imu.max_gap_s is refused.
  std::string y = test::ReadFile(b / "flight.yaml");
  y.replace(y.find("t_s: 0.000000000"), 16, "t_s: -5.0");
  std::ofstream(b / "late.yaml") << y;
  EXPECT_THROW(io::LoadFlight(b / "late.yaml"), InputError);
}

}  // namespace
}  // namespace driftlab
