// The simulator's files load as they are and keep the perfect-sensor round trip closed: the
// canonical formats carry enough digits.
#include <gtest/gtest.h>

#include <filesystem>

#include "driftlab/core/units.h"
#include "driftlab/ins/free_inertial.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/simulation_files.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

namespace fs = std::filesystem;

TEST(SimulateFiles, PerfectSensorFlightThroughTheFilesClosesTheRoundTrip) {
  sim::Scenario sc = test::HeliScenario();
  sc.profile.segments.resize(6);  // 26 minutes: turns and the climb
  sc.imu = sim::ImuErrorModel{};
  sc.imu.rate_hz = 100;
  sc.gnss.sigma_v_mps = 1e-6;
  sc.gnss.sigma_pos_m = 1e-6;
  const fs::path dir =
      fs::temp_directory_path() / ("driftlab_simfiles_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  io::WriteSimulation(sim::Simulate(sc, {}), dir.string());
  const Flight f = io::LoadFlight((dir / "flight.yaml").string(), {true});
  fs::remove_all(dir);

  const FreeInertialResult r = RunFreeInertial(f, Vec3::Zero());
  const test::NavErrors err = test::MaxNavErrors(r.nav, f.truth);
  const double max_pos = err.max_pos_m, max_att = err.max_att_rad;
  EXPECT_LT(max_pos, 0.5);
  EXPECT_LT(max_att, 2.0 * units::kArcsecToRad);  // truth.csv stores attitude to 1e-7 deg
  EXPECT_LT(r.stats.max_e_mps, 2e-3);
  EXPECT_LT(r.stats.max_n_mps, 2e-3);
  std::printf("through the files: max horizontal %.3g m, attitude %.3g arcsec, |dV| max %.2e m/s\n",
              max_pos, max_att / units::kArcsecToRad,
              std::max(r.stats.max_e_mps, r.stats.max_n_mps));
}

/// The GNSS antenna sits at the lever arm from the IMU: its position is the IMU's plus C_n_b l
/// in every axis (the simulator used to displace only the height).
TEST(SimulateLeverArm, TheAntennaPositionIsTheImuPositionPlusTheRotatedLeverArm) {
  sim::Scenario sc = test::HeliScenario();
  sc.profile.segments.resize(3);
  sc.gnss.sigma_pos_m = 0.0;
  sc.gnss.sigma_v_mps = 0.0;
  sc.gnss.outlier_fraction = 0.0;
  sc.gnss.lever_arm_b_m = Vec3(1.5, -2.0, 0.7);
  sim::SimulateOptions o;
  o.truth_at_imu_rate = true;
  const sim::SimOutput out = sim::Simulate(sc, o);
  size_t k = 0, checked = 0;
  for (const GnssSample& g : out.gnss) {
    while (k < out.truth.size() && out.truth[k].t_ns < g.t_ns) ++k;
    if (k >= out.truth.size() || out.truth[k].t_ns != g.t_ns) continue;
    const NavState& t = out.truth[k];
    const earth::Radii R = earth::RadiiAt(t.lat_rad);
    const Vec3 d_n((g.lon_rad - t.lon_rad) * (R.R_N + t.h_m) * std::cos(t.lat_rad),
                   (g.lat_rad - t.lat_rad) * (R.R_M + t.h_m), g.h_m - t.h_m);
    EXPECT_LT((d_n - t.C_n_b() * sc.gnss.lever_arm_b_m).norm(), 1e-6) << NsToSeconds(g.t_ns);
    ++checked;
  }
  EXPECT_GT(checked, 100u);
}

}  // namespace
}  // namespace driftlab
