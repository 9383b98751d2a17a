// The factor graph's drift-constancy check (solvers/drift_constancy.h): on a MEMS-class flight
// with a constant drift the two halves agree and the estimate is as without the check; with a
// drift that steps by 20 deg/h halfway the check names the axis and the sigma carries the step,
// so that it covers the drift of either half, which the whole-flight sigma alone does not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "cli_util.h"
#include "driftlab/core/units.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/simulation_files.h"
#include "driftlab/sim/simulator.h"
#include "driftlab/solvers/smoother_estimator.h"
#include "test_util.h"

namespace driftlab {
namespace {

constexpr double kToDegH = units::kRadPerSecToDegPerHour;

/// The 20-minute MEMS-class flight through its files, its flight file saying the grade (a
/// 5000 deg/h drift prior: the check runs by default) and the noise, plus `extra`.
io::FlightSetup MemsFlight(const test::TempDir& dir, const std::string& extra = "") {
  io::WriteSimulation(sim::Simulate(test::MemsScenario(1200.0, 0.3), {1}), dir.path().string());
  std::string y = test::ReadFile(dir / "flight.yaml");
  const size_t imu = y.find("imu: {");
  y.replace(imu, y.find('}', imu) - imu + 1,
            "imu: {file: imu.csv, format: increments, axes: rfu, grade: mems, "
            "arw_deg_per_sqrt_h: 0.3, vrw_mps_per_sqrt_h: 0.3}");
  std::ofstream(dir / "flight.yaml") << y << extra;
  return io::LoadFlightSetup(dir / "flight.yaml");
}

double Figure(const DriftEstimate& e, const std::string& key) {
  for (const auto& [k, v] : e.diagnostics.figures)
    if (k == key) return v;
  return kNaN;
}

bool Says(const DriftEstimate& e, const std::string& what) {
  for (const std::string& n : e.diagnostics.notes)
    if (n.find(what) != std::string::npos) return true;
  return false;
}

TEST(DriftConstancy, AConstantDriftPassesAndLeavesTheEstimateAsItWas) {
  test::TempDir dir("constancy_constant");
  io::FlightSetup s = MemsFlight(dir);
  ASSERT_EQ(s.smoother.constancy_check, SmootherConstancyCheck::kAuto);
  ASSERT_TRUE(s.smoother.ConstancyCheckRuns());  // the grade's 5000 deg/h prior
  const solvers::SmootherRun on = solvers::RunSmoother(s.flight, s.smoother);
  s.smoother.constancy_check = SmootherConstancyCheck::kOff;
  const solvers::SmootherRun off = solvers::RunSmoother(s.flight, s.smoother);
  ASSERT_TRUE(on.converged);
  EXPECT_EQ(Figure(on.estimate, "constancy_checked"), 1.0);
  EXPECT_TRUE(std::isnan(Figure(off.estimate, "constancy_checked")));
  EXPECT_TRUE(Says(on.estimate, "the two halves (split at")) << on.estimate.summary;
  EXPECT_FALSE(Says(on.estimate, "disagree")) << on.estimate.summary;
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(on.estimate.drift_b(i), off.estimate.drift_b(i));
    EXPECT_EQ(on.estimate.sigma_b(i), off.estimate.sigma_b(i));
    // Each half is a flight of its own: within 3 sigma of the truth, with a sigma about sqrt(2)
    // of the whole flight's.
    const std::string p = std::string("_") + "xyz"[i] + "_deg_per_h";
    for (const char* half : {"constancy_half_1_", "constancy_half_2_"}) {
      const double d = Figure(on.estimate, half + std::string("drift") + p);
      const double sg = Figure(on.estimate, half + std::string("sigma") + p);
      EXPECT_LT(std::abs(d - (*s.flight.truth_drift_b)(i)*kToDegH), 3.0 * sg) << half << i;
      EXPECT_GT(sg, 1.1 * on.estimate.sigma_b(i) * kToDegH) << half << i;
    }
  }
  // The key: on forces it, off is honoured from the file.
  test::TempDir dir2("constancy_key");
  EXPECT_EQ(MemsFlight(dir2, "smoother: {drift_constancy_check: off}\n").smoother.constancy_check,
            SmootherConstancyCheck::kOff);
}

TEST(DriftConstancy, ADriftStepHalfwayIsNamedAndItsSigmaCoversBothHalves) {
  test::TempDir dir("constancy_step");
  io::FlightSetup s = MemsFlight(dir);
  // The x gyro's drift steps by +20 deg/h at the middle of the flight.
  const double step = 20.0 / kToDegH;
  const TimeNs t_mid =
      s.flight.initial.t_ns + (s.flight.imu.back().t_ns - s.flight.initial.t_ns) / 2;
  TimeNs prev = s.flight.initial.t_ns;
  for (ImuSample& m : s.flight.imu) {
    if (m.t_ns > t_mid) m.dtheta_b.x() += step * DtSeconds(prev, m.t_ns);
    prev = m.t_ns;
  }
  const double first = s.flight.truth_drift_b->x() * kToDegH, second = first + 20.0;
  const solvers::SmootherRun on = solvers::RunSmoother(s.flight, s.smoother);
  s.smoother.constancy_check = SmootherConstancyCheck::kOff;
  const solvers::SmootherRun off = solvers::RunSmoother(s.flight, s.smoother);
  ASSERT_TRUE(on.converged);
  const double x = on.estimate.drift_b.x() * kToDegH, sx = on.estimate.sigma_b.x() * kToDegH;
  const double sx_off = off.estimate.sigma_b.x() * kToDegH;
  std::printf("x %.2f +/- %.2f deg/h (without the check +/- %.2f); halves %.2f and %.2f\n", x, sx,
              sx_off, Figure(on.estimate, "constancy_half_1_drift_x_deg_per_h"),
              Figure(on.estimate, "constancy_half_2_drift_x_deg_per_h"));
  EXPECT_TRUE(Says(on.estimate, "warning: axis x: the two halves of the flight disagree"))
      << on.estimate.summary;
  EXPECT_FALSE(Says(on.estimate, "axis y: the two halves")) << on.estimate.summary;
  EXPECT_FALSE(Says(on.estimate, "axis z: the two halves")) << on.estimate.summary;
  EXPECT_EQ(on.estimate.drift_b.x(), off.estimate.drift_b.x());  // the value stays
  // The halves find the drift each had.
  EXPECT_NEAR(Figure(on.estimate, "constancy_half_1_drift_x_deg_per_h"), first, 3.0);
  EXPECT_NEAR(Figure(on.estimate, "constancy_half_2_drift_x_deg_per_h"), second, 3.0);
  // Without the check the sigma covers neither half's drift; with it, both.
  EXPECT_GT(std::abs(x - first), 3.0 * sx_off);
  EXPECT_GT(std::abs(x - second), 3.0 * sx_off);
  EXPECT_LT(std::abs(x - first), 2.0 * sx);
  EXPECT_LT(std::abs(x - second), 2.0 * sx);
  // The history and the covariance carry the same sigma.
  EXPECT_DOUBLE_EQ(on.estimate.history.back().sigma_b.x(), on.estimate.sigma_b.x());
  ASSERT_GT(on.covariance_c.rows(), 0);
  EXPECT_NEAR(std::sqrt(on.covariance_c(0, 0)), on.estimate.sigma_b.x(), 1e-9 * sx / kToDegH);
}

}  // namespace
}  // namespace driftlab
