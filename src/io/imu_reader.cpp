#include "driftlab/io/imu_reader.h"

#include <sys/mman.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>

#include "driftlab/core/input_error.h"
#include "driftlab/io/csv_reader.h"
#include "driftlab/io/mat_table.h"
#include "driftlab/io/text_writer.h"

namespace driftlab::io {
namespace {

// Plausibility limits. Beyond kMaxRateRadps (about 2300 deg/s, above any MEMS full scale) a
// rate is most likely in deg/s; beyond kMaxSpecificForce an accelerometer is saturated or in
// another unit.
constexpr double kMaxRateRadps = 40.0;
constexpr double kMaxSpecificForceMps2 = 400.0;

struct Columns {
  int t, x, y, z, fx, fy, fz;
  int status = -1;  // umn_thor: rows with imu_status 0 carry no data
  bool rates;
};

template <class Rows>
Columns Resolve(const Rows& r, const std::string& format) {
  auto req = [&](const char* n) { return r.Require(n); };
  if (format == "increments" || format == "rates") {
    if (r.HasColumn("dtheta_x_rad")) {
      return {req("t_s"),
              req("dtheta_x_rad"),
              req("dtheta_y_rad"),
              req("dtheta_z_rad"),
              req("dvel_x_mps"),
              req("dvel_y_mps"),
              req("dvel_z_mps"),
              -1,
              false};
    }
    if (r.HasColumn("w_x_radps")) {
      return {req("t_s"),
              req("w_x_radps"),
              req("w_y_radps"),
              req("w_z_radps"),
              req("f_x_mps2"),
              req("f_y_mps2"),
              req("f_z_mps2"),
              -1,
              true};
    }
    throw InputError(r.path() + ":1", std::string("unrecognised IMU header; expected '") +
                                          kImuIncrementsHeader + "' or '" + kImuRatesHeader + "'");
  }
  if (format == "inertialnav_x8") {
    return {req("t_boot_s"),
            req("gyr_x_radps"),
            req("gyr_y_radps"),
            req("gyr_z_radps"),
            req("acc_x_mps2"),
            req("acc_y_mps2"),
            req("acc_z_mps2"),
            -1,
            true};
  }
  if (format == "umn_thor") {
    Columns c{req("t_s"),
              req("p_radps"),
              req("q_radps"),
              req("r_radps"),
              req("ax_mps2"),
              req("ay_mps2"),
              req("az_mps2"),
              -1,
              true};
    c.status = r.Find("imu_status");
    return c;
  }
  throw InputError(r.path(), "unknown IMU format '" + format +
                                 "' (expected increments|rates|inertialnav_x8|umn_thor)");
}

/// Ask for transparent huge pages on the 2 MiB-aligned inside of a large buffer about to be
/// filled: on a virtual machine a 4 KiB page fault costs about 10 us, and an hour of samples is
/// 5000 of them. Only advice: where it is not supported nothing changes.
void AdviseHugePages(void* data, size_t bytes) {
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

std::string Fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

/// The rows of a CSV file or of a MAT variable, checked and converted alike.
template <class Rows>
ImuLog ReadImuRows(Rows& r, const std::string& path, const std::string& format,
                   const ImuReadOptions& o) {
  const Columns c = Resolve(r, format);
  const std::string axes =
      !o.axes.empty() ? o.axes
                      : (format == "inertialnav_x8" || format == "umn_thor" ? "frd" : "rfu");
  const Mat3 C = o.C_b_s * AxesToRfu(axes);

  ImuLog log;
  std::vector<ImuSample>& out = log.samples;
  out.reserve(r.EstimatedRows());  // no regrowth (and no transient copy) for a long log
  AdviseHugePages(out.data(), out.capacity() * sizeof(ImuSample));
  bool have_prev = false;
  double t_prev = 0.0;
  Vec3 w_prev = Vec3::Zero(), f_prev = Vec3::Zero();
  while (r.Next()) {
    if (c.status >= 0 && r.Number(c.status) == 0.0) continue;
    const double t = r.Time(c.t);
    const Vec3 a(r.Number(c.x), r.Number(c.y), r.Number(c.z));
    const Vec3 b(r.Number(c.fx), r.Number(c.fy), r.Number(c.fz));
    if (have_prev) {
      if (t == t_prev)
        r.Fail("duplicate timestamp t=" + Fmt(t) + " s (expected strictly increasing time)");
      if (t < t_prev)
        r.Fail("time goes backwards: t=" + Fmt(t) + " s after " + Fmt(t_prev) +
               " s (expected strictly increasing time)");
      if (SecondsToNs(t) == SecondsToNs(t_prev))
        r.Fail("t=" + Fmt(t) +
               " s is less than 1 ns after the previous row (expected strictly "
               "increasing time at nanosecond resolution)");
      if (t - t_prev > o.max_gap_s && o.allow_gaps) {
        log.gaps.push_back({SecondsToNs(t_prev), SecondsToNs(t), r.line()});
      } else if (t - t_prev > o.max_gap_s)
        r.Fail("gap of " + Fmt(t - t_prev) +
               " s between IMU samples (limit imu.max_gap_s = " + Fmt(o.max_gap_s) + " s)");
    }
    const double dt = have_prev ? t - t_prev : 0.0;
    // Magnitude checks in rate units.
    const Vec3 w = c.rates ? a : (dt > 0 ? Vec3(a / dt) : Vec3::Zero());
    const Vec3 f = c.rates ? b : (dt > 0 ? Vec3(b / dt) : Vec3::Zero());
    if (w.cwiseAbs().maxCoeff() > kMaxRateRadps)
      r.Fail("angular rate of " + Fmt(w.cwiseAbs().maxCoeff()) + " rad/s is implausible (limit " +
             Fmt(kMaxRateRadps) + " rad/s): likely deg/s where rad/s is declared");
    if (f.cwiseAbs().maxCoeff() > kMaxSpecificForceMps2)
      r.Fail("specific force of " + Fmt(f.cwiseAbs().maxCoeff()) + " m/s^2 is implausible (limit " +
             Fmt(kMaxSpecificForceMps2) + " m/s^2)");
    if (!have_prev) {
      log.t_start_ns = SecondsToNs(t);  // the first row opens the first interval...
      log.first_a = C * a;              // ...or is the increment from initial.t_s (loader)
      log.first_b = C * b;
      log.rates = c.rates;
    } else if (!log.gaps.empty() && log.gaps.back().to_ns == SecondsToNs(t)) {
      // The row after a gap only opens the next interval: no increment spans the gap.
    } else {
      ImuSample s;
      s.t_ns = SecondsToNs(t);
      if (c.rates) {
        s.dtheta_b = C * (0.5 * (w_prev + a) * dt);
        s.dvel_b = C * (0.5 * (f_prev + b) * dt);
      } else {
        s.dtheta_b = C * a;
        s.dvel_b = C * b;
      }
      out.push_back(s);
    }
    have_prev = true;
    t_prev = t;
    w_prev = a;
    f_prev = b;
  }
  if (r.rows_read() == 0) throw InputError(path, "header only: expected IMU data rows");
  if (out.empty()) throw InputError(path, "only one IMU row: expected at least two");
  return log;
}

}  // namespace

Mat3 AxesToRfu(const std::string& axes) {
  if (axes == "rfu") return Mat3::Identity();
  if (axes == "frd") {
    Mat3 C;  // x_rfu = y_frd (right), y_rfu = x_frd (forward), z_rfu = -z_frd (up)
    C << 0, 1, 0, 1, 0, 0, 0, 0, -1;
    return C;
  }
  if (axes == "flu") {
    Mat3 C;  // x_rfu = -y_flu, y_rfu = x_flu, z_rfu = z_flu
    C << 0, -1, 0, 1, 0, 0, 0, 0, 1;
    return C;
  }
  throw InputError("", "unknown axes '" + axes + "' (expected rfu|frd|flu)");
}

ImuLog ReadImu(const std::string& path, const ImuReadOptions& o) {
  if (o.format == "mat") {
    MatTable r(path, o.mat);
    return ReadImuRows(r, path, o.mat.layout.empty() ? "increments" : o.mat.layout, o);
  }
  CsvReader r(path);
  return ReadImuRows(r, path, o.format, o);
}

void WriteImuIncrements(const std::string& path, const std::vector<ImuSample>& imu) {
  TextWriter w(path);
  w.Line(kImuIncrementsHeader);
  char buf[256];
  for (const ImuSample& s : imu) {
    const int n = std::snprintf(buf, sizeof buf, "%.9f,%.12e,%.12e,%.12e,%.12e,%.12e,%.12e",
                                NsToSeconds(s.t_ns), s.dtheta_b.x(), s.dtheta_b.y(), s.dtheta_b.z(),
                                s.dvel_b.x(), s.dvel_b.y(), s.dvel_b.z());
    w.Raw(buf, n);
  }
  w.Close();
}

}  // namespace driftlab::io
