// The UMN Thor reader restores the raw sensors: known answers on a written log, the grid evidence
// on the bundled one, and refusals of logs whose frames do not match.
#include "driftlab/io/umn_thor_raw.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "cli_util.h"
#include "driftlab/core/input_error.h"
#include "driftlab/core/units.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/imu_reader.h"
#include "test_util.h"

namespace driftlab::io {
namespace {

constexpr double kQw = kThorGyroQuantumRadps, kQf = kThorAccelQuantumMps2;

/// A 50 Hz log of 20 frames: raw sensors on the grid; the EKF starts at frame 6 and its biases
/// (changing each frame) are subtracted from the logged values from there on.
struct WrittenLog {
  std::string imu, nav;
  std::vector<double> t;
  std::vector<Vec3> w_raw, f_raw;  // file (FRD) axes
};

WrittenLog WriteLog(const test::TempDir& dir, bool drop_imu_frame = false) {
  WrittenLog log;
  log.imu = dir / "imu.csv";
  log.nav = dir / "nav.csv";
  std::ofstream imu(log.imu), nav(log.nav);
  imu << "# t_s,p_radps,q_radps,r_radps,ax_mps2,ay_mps2,az_mps2,hx,hy,hz,imu_status\n";
  nav << "# t_s,nav_lat_rad,nav_lon_rad,nav_alt_m,nav_vn_mps,nav_ve_mps,nav_vd_mps,phi_rad,"
         "theta_rad,psi_rad,p_bias_radps,q_bias_radps,r_bias_radps,ax_bias_mps2,ay_bias_mps2,"
         "az_bias_mps2,nav_valid,mode\n";
  char line[512];
  for (int k = 0; k < 20; ++k) {
    const double t = 0.021 + 0.02 * k;
    const Vec3 w = kQw * Vec3(-23 + k, 3 - k % 4, 7);
    const Vec3 f = kQf * Vec3(45, -12 + k % 3, -300 + k);
    const bool ekf = k >= 6;
    const Vec3 bw = ekf ? Vec3(-0.0203 + 1e-5 * k, -0.00079, 0.0029) : Vec3::Zero();
    const Vec3 bf = ekf ? Vec3(0.11, -0.05 + 1e-3 * k, 0.2) : Vec3::Zero();
    const Vec3 wl = w - bw, fl = f - bf;
    log.t.push_back(t);
    log.w_raw.push_back(w);
    log.f_raw.push_back(f);
    if (!(drop_imu_frame && k == 12)) {
      std::snprintf(line, sizeof line, "%.3f,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,0.3,0,-0.8,3\n", t,
                    wl.x(), wl.y(), wl.z(), fl.x(), fl.y(), fl.z());
      imu << line;
    }
    std::snprintf(line, sizeof line,
                  "%.3f,%s,0,250,0,0,0,0,0,0,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,1,1\n", t,
                  ekf ? "0.791" : "0", bw.x(), bw.y(), bw.z(), bf.x(), bf.y(), bf.z());
    nav << line;
  }
  return log;
}

TEST(UmnThorRaw, RestoredIncrementsAreTheTrapezoidsOfTheRawSensors) {
  test::TempDir dir("thor_raw");
  const WrittenLog log = WriteLog(dir);
  ImuReadOptions o;
  o.format = "umn_thor";
  ImuLog imu = ReadImu(log.imu, o);
  const ImuLog logged = imu;
  const Mat3 C = AxesToRfu("frd");
  const RawRestoreReport r = RestoreThorRawSensors(log.imu, log.nav, C, &imu);
  EXPECT_EQ(r.frames, 14);
  EXPECT_NEAR(r.ekf_start_s, 0.141, 1e-12);
  EXPECT_DOUBLE_EQ(r.gyro_on_grid_restored, 1.0);
  EXPECT_DOUBLE_EQ(r.accel_on_grid_restored, 1.0);
  EXPECT_LT(r.gyro_on_grid_logged, 0.1);
  EXPECT_LT(r.accel_on_grid_logged, 0.1);
  ASSERT_EQ(imu.samples.size(), 19u);
  double changed = 0.0;
  for (size_t i = 0; i < imu.samples.size(); ++i) {
    const size_t k = i + 1;  // the sample over (t[k-1], t[k]]
    const double dt = log.t[k] - log.t[k - 1];
    const Vec3 dtheta = C * (0.5 * (log.w_raw[k - 1] + log.w_raw[k]) * dt);
    const Vec3 dvel = C * (0.5 * (log.f_raw[k - 1] + log.f_raw[k]) * dt);
    EXPECT_LT((imu.samples[i].dtheta_b - dtheta).norm(), 1e-12) << "frame " << k;
    EXPECT_LT((imu.samples[i].dvel_b - dvel).norm(), 1e-10) << "frame " << k;
    changed = std::max(changed, (logged.samples[i].dtheta_b - dtheta).norm());
  }
  EXPECT_GT(changed, 1e-4) << "the log was compensated: restoring must change it";
}

TEST(UmnThorRaw, AnEkfFrameThatIsNotAnImuFrameIsRefused) {
  test::TempDir dir("thor_raw_frames");
  const WrittenLog log = WriteLog(dir, /*drop_imu_frame=*/true);
  ImuReadOptions o;
  o.format = "umn_thor";
  o.max_gap_s = 1.0;
  ImuLog imu = ReadImu(log.imu, o);
  try {
    RestoreThorRawSensors(log.imu, log.nav, AxesToRfu("frd"), &imu);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("1 frames with a running EKF are not frames of"),
              std::string::npos)
        << e.what();
  }
}

TEST(UmnThorRaw, TheBundledLogIsCompensatedAndItsRestoredSensorsLieOnTheGrid) {
  const std::string dir = test::SourcePath("datasets/umn-thor-flight75/");
  ImuReadOptions o;
  o.format = "umn_thor";
  ImuLog imu = ReadImu(dir + "imu.csv", o);
  const RawRestoreReport r =
      RestoreThorRawSensors(dir + "imu.csv", dir + "nav.csv", AxesToRfu("frd"), &imu);
  EXPECT_NEAR(r.ekf_start_s, 24.80, 0.011);
  EXPECT_GT(r.frames, 33000);
  EXPECT_LT(r.gyro_on_grid_logged, 0.03);
  EXPECT_GT(r.gyro_on_grid_restored, 0.998);
  EXPECT_LT(r.accel_on_grid_logged, 0.03);
  EXPECT_GT(r.accel_on_grid_restored, 0.95);
  // After landing (630-690 s, stationary), the forward gyro (p, body y in RFU) of the restored
  // log reads the bias of the README's correction, about -4140 deg/h.
  double sum = 0.0, dt = 0.0;
  for (const ImuSample& s : imu.samples) {
    const double t = NsToSeconds(s.t_ns);
    if (t > 630.0 && t < 690.0) {
      sum += s.dtheta_b.y();
      dt += 0.02;
    }
  }
  EXPECT_NEAR(units::RadToDeg(sum / dt) * 3600.0, -4140.0, 60.0);
}

TEST(UmnThorRaw, TheLoaderRestoresByDefaultAndSaysSo) {
  const FlightSetup s = LoadFlightSetup(test::SourcePath("configs/umn_thor_flight75.yaml"));
  bool evidence = false;
  for (const std::string& n : s.flight.model.notes)
    evidence |= n.find("the onboard EKF's biases added back from 24.80 s") != std::string::npos;
  EXPECT_TRUE(evidence);
  bool warned = false;
  for (const std::string& w : s.flight.warnings)
    warned |= w.find("restore_raw") != std::string::npos;
  EXPECT_FALSE(warned);
}

}  // namespace
}  // namespace driftlab::io
