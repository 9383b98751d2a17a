#include "driftlab/io/onboard_reader.h"

#include "driftlab/core/input_error.h"
#include "driftlab/io/csv_reader.h"
#include "driftlab/io/imu_reader.h"

namespace driftlab::io {

OnboardGyroBias ReadOnboardGyroBias(const std::string& path, const std::string& format) {
  if (format != "umn_thor_nav")
    throw InputError(path,
                     "unknown onboard_gyro_bias format '" + format + "' (expected umn_thor_nav)");
  CsvReader r(path);
  const int t = r.Require("t_s"), p = r.Require("p_bias_radps"), q = r.Require("q_bias_radps");
  const int rr = r.Require("r_bias_radps"), lat = r.Require("nav_lat_rad");
  const Mat3 C = AxesToRfu("frd");
  OnboardGyroBias out;
  out.label = "onboard 15-state EKF (nav.csv)";
  while (r.Next()) {
    if (r.Number(lat) == 0.0) continue;  // EKF not started
    const TimeNs t_ns = SecondsToNs(r.Time(t));
    if (!out.t_ns.empty() && t_ns <= out.t_ns.back())
      r.Fail("time not strictly increasing (expected strictly increasing time)");
    out.t_ns.push_back(t_ns);
    out.bias_b.push_back(C * Vec3(r.Number(p), r.Number(q), r.Number(rr)));
  }
  if (out.t_ns.empty()) throw InputError(path, "no rows with a running onboard EKF");
  return out;
}

}  // namespace driftlab::io
