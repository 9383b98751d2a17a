#include "driftlab/io/umn_thor_raw.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "driftlab/core/input_error.h"
#include "driftlab/io/csv_reader.h"

namespace driftlab::io {
namespace {

struct Bias {
  Vec3 gyro_radps = Vec3::Zero();  // file (FRD) axes
  Vec3 accel_mps2 = Vec3::Zero();
};

bool OnGrid(double v, double quantum) {
  const double r = v / quantum;
  return std::abs(r - std::round(r)) < 0.01;
}

bool AllOnGrid(const Vec3& v, double quantum) {
  return OnGrid(v.x(), quantum) && OnGrid(v.y(), quantum) && OnGrid(v.z(), quantum);
}

}  // namespace

RawRestoreReport RestoreThorRawSensors(const std::string& imu_path, const std::string& nav_path,
                                       const Mat3& C_b_s, ImuLog* log) {
  // The EKF's biases by frame. Rows before the EKF starts are all zero (nav_lat_rad == 0).
  std::unordered_map<TimeNs, Bias> bias_at;
  RawRestoreReport report;
  {
    CsvReader nav(nav_path);
    const int t = nav.Require("t_s"), lat = nav.Require("nav_lat_rad");
    const int p = nav.Require("p_bias_radps"), q = nav.Require("q_bias_radps"),
              r = nav.Require("r_bias_radps");
    const int ax = nav.Require("ax_bias_mps2"), ay = nav.Require("ay_bias_mps2"),
              az = nav.Require("az_bias_mps2");
    bool started = false;
    while (nav.Next()) {
      if (nav.Number(lat) == 0.0) {
        if (started) nav.Fail("the onboard EKF stops after it started (expected it to run on)");
        continue;
      }
      const double t_s = nav.Time(t);
      if (!started) report.ekf_start_s = t_s;
      started = true;
      Bias b;
      b.gyro_radps = Vec3(nav.NumberIn(p, -1.0, 1.0, "rad/s"), nav.NumberIn(q, -1.0, 1.0, "rad/s"),
                          nav.NumberIn(r, -1.0, 1.0, "rad/s"));
      b.accel_mps2 =
          Vec3(nav.NumberIn(ax, -10.0, 10.0, "m/s^2"), nav.NumberIn(ay, -10.0, 10.0, "m/s^2"),
               nav.NumberIn(az, -10.0, 10.0, "m/s^2"));
      if (!bias_at.emplace(SecondsToNs(t_s), b).second)
        nav.Fail("duplicate time (expected one row per frame)");
    }
    if (!started) throw InputError(nav_path, "no rows with a running onboard EKF");
  }

  // The logged sensors of every frame (rates, file axes): the evidence, and the frame times.
  std::unordered_map<TimeNs, bool> frame_seen;
  long gyro_logged = 0, gyro_restored = 0, accel_logged = 0, accel_restored = 0;
  {
    CsvReader imu(imu_path);
    const int t = imu.Require("t_s"), p = imu.Require("p_radps"), q = imu.Require("q_radps"),
              r = imu.Require("r_radps");
    const int ax = imu.Require("ax_mps2"), ay = imu.Require("ay_mps2"), az = imu.Require("az_mps2");
    while (imu.Next()) {
      const TimeNs t_ns = SecondsToNs(imu.Time(t));
      auto it = bias_at.find(t_ns);
      if (it == bias_at.end()) continue;
      frame_seen[t_ns] = true;
      const Vec3 w(imu.Number(p), imu.Number(q), imu.Number(r));
      const Vec3 f(imu.Number(ax), imu.Number(ay), imu.Number(az));
      ++report.frames;
      gyro_logged += AllOnGrid(w, kThorGyroQuantumRadps);
      gyro_restored += AllOnGrid(w + it->second.gyro_radps, kThorGyroQuantumRadps);
      accel_logged += AllOnGrid(f, kThorAccelQuantumMps2);
      accel_restored += AllOnGrid(f + it->second.accel_mps2, kThorAccelQuantumMps2);
    }
  }
  if (report.frames == 0)
    throw InputError(nav_path, "no frame of the onboard EKF is a frame of " + imu_path +
                                   " (expected the same 50 Hz frame times)");
  if (static_cast<size_t>(report.frames) != bias_at.size())
    throw InputError(nav_path, std::to_string(bias_at.size() - frame_seen.size()) +
                                   " frames with a running EKF are not frames of " + imu_path +
                                   " (expected the same 50 Hz frame times)");
  const double n = static_cast<double>(report.frames);
  report.gyro_on_grid_logged = gyro_logged / n;
  report.gyro_on_grid_restored = gyro_restored / n;
  report.accel_on_grid_logged = accel_logged / n;
  report.accel_on_grid_restored = accel_restored / n;

  // The increments are trapezoids of the rates over (previous frame, frame]: add the trapezoid of
  // the biases over the same interval. A frame before the EKF starts has no bias (zero).
  auto bias_of = [&](TimeNs t_ns) {
    auto it = bias_at.find(t_ns);
    return it == bias_at.end() ? Bias{} : it->second;
  };
  TimeNs prev = log->t_start_ns;
  size_t gap = 0;
  {
    const Bias b0 = bias_of(prev);
    if (log->rates) {
      log->first_a += C_b_s * b0.gyro_radps;
      log->first_b += C_b_s * b0.accel_mps2;
    }
  }
  for (ImuSample& s : log->samples) {
    // The row after a gap opens the next interval.
    while (gap < log->gaps.size() && log->gaps[gap].to_ns < s.t_ns) {
      if (log->gaps[gap].to_ns > prev) prev = log->gaps[gap].to_ns;
      ++gap;
    }
    const double dt = DtSeconds(prev, s.t_ns);
    const Bias a = bias_of(prev), b = bias_of(s.t_ns);
    s.dtheta_b += C_b_s * (0.5 * (a.gyro_radps + b.gyro_radps) * dt);
    s.dvel_b += C_b_s * (0.5 * (a.accel_mps2 + b.accel_mps2) * dt);
    prev = s.t_ns;
  }
  return report;
}

}  // namespace driftlab::io
