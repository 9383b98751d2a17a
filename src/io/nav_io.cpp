#include "driftlab/io/nav_io.h"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

#include "driftlab/core/input_error.h"
#include "driftlab/core/units.h"
#include "driftlab/io/csv_reader.h"
#include "driftlab/io/text_writer.h"

namespace driftlab::io {
namespace {

/// Appends ",v" (just "v" to an empty line), v as printf("%.<digits>f") writes it: both are
/// exact. std::to_chars is several times faster than printf, a fifth of an `ins` run's time.
void Fixed(std::string* line, double v, int digits) {
  char buf[400];  // the largest finite double has 309 digits before the point
  const char* end = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, digits).ptr;
  if (!line->empty()) line->push_back(',');
  line->append(buf, static_cast<size_t>(end - buf));
}

}  // namespace

std::vector<NavState> ReadNav(const std::string& path, TimeNs until_ns) {
  CsvReader r(path);
  const int t = r.Require("t_s"), lat = r.Require("lat_deg"), lon = r.Require("lon_deg");
  const int h = r.Require("h_m"), ve = r.Require("v_e_mps"), vn = r.Require("v_n_mps");
  const int vu = r.Require("v_u_mps"), roll = r.Require("roll_deg");
  const int pitch = r.Require("pitch_deg"), hdg = r.Require("heading_deg");
  constexpr double kMaxNavSpeedMps = 2000.0;
  std::vector<NavState> out;
  out.reserve(r.EstimatedRows());
  while ((out.empty() || out.back().t_ns < until_ns) && r.Next()) {
    const TimeNs t_ns = SecondsToNs(r.Time(t));
    if (!out.empty() && t_ns <= out.back().t_ns)
      r.Fail(t_ns == out.back().t_ns ? "duplicate timestamp (expected strictly increasing time)"
                                     : "time goes backwards (expected strictly increasing time)");
    const double lat_deg = r.Number(lat);
    if (std::abs(lat_deg) > 90.0) r.Fail("lat_deg outside [-90, 90]");
    EulerAngles e;
    e.roll_rad = units::DegToRad(r.NumberIn(roll, -360.0, 360.0, "deg"));
    e.pitch_rad = units::DegToRad(r.Number(pitch));
    e.heading_rad = units::DegToRad(r.NumberIn(hdg, -720.0, 720.0, "deg"));
    if (std::abs(e.pitch_rad) > units::kPi / 2 + 1e-9) r.Fail("pitch_deg outside [-90, 90]");
    const double lon_deg = r.NumberIn(lon, -360.0, 360.0, "deg");
    const double h_m = r.NumberIn(h, -1000.0, 1.0e5, "m");
    const Vec3 v_n(r.NumberIn(ve, -kMaxNavSpeedMps, kMaxNavSpeedMps, "m/s"),
                   r.NumberIn(vn, -kMaxNavSpeedMps, kMaxNavSpeedMps, "m/s"),
                   r.NumberIn(vu, -kMaxNavSpeedMps, kMaxNavSpeedMps, "m/s"));
    out.push_back(
        MakeNavState(t_ns, units::DegToRad(lat_deg), units::DegToRad(lon_deg), h_m, v_n, e));
  }
  if (out.empty()) throw InputError(path, "header only: expected data rows");
  return out;
}

void WriteNav(const std::string& path, const std::vector<NavState>& nav) {
  TextWriter w(path);
  w.Line(kNavHeader);
  std::string line;
  for (const NavState& s : nav) {
    if (!(std::isfinite(s.lat_rad) && std::isfinite(s.lon_rad) && std::isfinite(s.h_m) &&
          s.v_n.allFinite() && s.q_n_b.coeffs().allFinite()))
      throw std::runtime_error(path + ": the navigation solution is not finite at t = " +
                               std::to_string(NsToSeconds(s.t_ns)) +
                               " s (the run diverged); nothing was written");
    const EulerAngles e = s.euler();
    // "%.6f,%.11f,%.11f,%.4f,%.6f,%.6f,%.6f,%.7f,%.7f,%.7f"
    line.clear();
    Fixed(&line, NsToSeconds(s.t_ns), 6);
    Fixed(&line, units::RadToDeg(s.lat_rad), 11);
    Fixed(&line, units::RadToDeg(s.lon_rad), 11);
    Fixed(&line, s.h_m, 4);
    for (int i = 0; i < 3; ++i) Fixed(&line, s.v_n[i], 6);
    Fixed(&line, units::RadToDeg(e.roll_rad), 7);
    Fixed(&line, units::RadToDeg(e.pitch_rad), 7);
    Fixed(&line, units::RadToDeg(e.heading_rad), 7);
    w.Raw(line.data(), static_cast<int>(line.size()));
  }
  w.Close();
}

}  // namespace driftlab::io
