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

}  // namespace
}  // namespace driftlab
