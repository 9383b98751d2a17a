#include "driftlab/io/nav_io.h"

#include <cmath>

#include "driftlab/core/units.h"
#include "driftlab/io/csv_reader.h"
#include "driftlab/io/input_error.h"
#include "driftlab/io/text_writer.h"

namespace driftlab::io {

std::vector<NavState> ReadNav(const std::string& path) {
  CsvReader r(path);
  const int t = r.Require("t_s"), lat = r.Require("lat_deg"), lon = r.Require("lon_deg");
  const int h = r.Require("h_m"), ve = r.Require("v_e_mps"), vn = r.Require("v_n_mps");
  const int vu = r.Require("v_u_mps"), roll = r.Require("roll_deg");
  const int pitch = r.Require("pitch_deg"), hdg = r.Require("heading_deg");
  std::vector<NavState> out;
  while (r.Next()) {
    const TimeNs t_ns = SecondsToNs(r.Number(t));
    if (!out.empty() && t_ns <= out.back().t_ns)
      r.Fail(t_ns == out.back().t_ns ? "duplicate timestamp (expected strictly increasing time)"
                                     : "time goes backwards (expected strictly increasing time)");
    const double lat_deg = r.Number(lat);
    if (std::abs(lat_deg) > 90.0) r.Fail("lat_deg outside [-90, 90]");
    EulerAngles e;
    e.roll_rad = units::DegToRad(r.Number(roll));
    e.pitch_rad = units::DegToRad(r.Number(pitch));
    e.heading_rad = units::DegToRad(r.Number(hdg));
    if (std::abs(e.pitch_rad) > units::kPi / 2 + 1e-9) r.Fail("pitch_deg outside [-90, 90]");
    out.push_back(MakeNavState(t_ns, units::DegToRad(lat_deg), units::DegToRad(r.Number(lon)),
                               r.Number(h), Vec3(r.Number(ve), r.Number(vn), r.Number(vu)), e));
  }
  if (out.empty()) throw InputError(path, "header only: expected data rows");
  return out;
}

void WriteNav(const std::string& path, const std::vector<NavState>& nav) {
  TextWriter w(path);
  w.Line(kNavHeader);
  for (const NavState& s : nav) {
    const EulerAngles e = s.euler();
    w.Printf("%.6f,%.11f,%.11f,%.4f,%.6f,%.6f,%.6f,%.7f,%.7f,%.7f", NsToSeconds(s.t_ns),
             units::RadToDeg(s.lat_rad), units::RadToDeg(s.lon_rad), s.h_m, s.v_n.x(), s.v_n.y(),
             s.v_n.z(), units::RadToDeg(e.roll_rad), units::RadToDeg(e.pitch_rad),
             units::RadToDeg(e.heading_rad));
  }
  w.Close();
}

}  // namespace driftlab::io
