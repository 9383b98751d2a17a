#include "driftlab/io/gnss_reader.h"

#include <cmath>
#include <cstdio>

#include "driftlab/core/input_error.h"
#include "driftlab/core/units.h"
#include "driftlab/io/csv_reader.h"
#include "driftlab/io/mat_table.h"
#include "driftlab/io/text_writer.h"

namespace driftlab::io {
namespace {
constexpr double kMaxSpeedMps = 600.0;
std::string Fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

/// The rows of a CSV file or of a MAT variable, checked and converted alike.
template <class Rows>
std::vector<GnssSample> ReadGnssRows(Rows& r, const std::string& path, const std::string& format,
                                     const GnssReadOptions& o) {
  int t, lat, lon, h, ve, vn, vu, sv = -1, sp = -1, sats = -1;
  double vu_sign = 1.0;
  if (format == "canonical") {
    t = r.Require("t_s"), lat = r.Require("lat_deg"), lon = r.Require("lon_deg");
    h = r.Require("h_m"), ve = r.Require("v_e_mps"), vn = r.Require("v_n_mps");
    vu = r.Require("v_u_mps");
    sv = r.Find("sigma_v_mps"), sp = r.Find("sigma_pos_m");
  } else if (format == "inertialnav_x8") {
    t = r.Require("t_boot_s"), lat = r.Require("lat_deg"), lon = r.Require("lon_deg");
    h = r.Require("alt_m"), ve = r.Require("vel_east_mps_derived");
    vn = r.Require("vel_north_mps_derived"), vu = r.Require("vel_down_mps");
    vu_sign = -1.0;
  } else if (format == "umn_thor") {
    t = r.Require("t_s"), lat = r.Require("lat_deg"), lon = r.Require("lon_deg");
    h = r.Require("alt_m"), ve = r.Require("ve_mps"), vn = r.Require("vn_mps");
    vu = r.Require("vd_mps");
    sats = r.Find("sat_visible");
    vu_sign = -1.0;
  } else {
    throw InputError(
        path, "unknown GNSS format '" + format + "' (expected canonical|inertialnav_x8|umn_thor)");
  }
  std::vector<GnssSample> out;
  out.reserve(r.EstimatedRows());
  double t_prev = -1e300;
  while (r.Next()) {
    if (sats >= 0 && r.Number(sats) < 4) continue;  // no fix
    GnssSample g;
    const double ts = r.Time(t);
    if (!out.empty() && ts == t_prev)
      r.Fail("duplicate timestamp t=" + Fmt(ts) + " s (expected strictly increasing time)");
    if (!out.empty() && ts < t_prev)
      r.Fail("time goes backwards: t=" + Fmt(ts) + " s after " + Fmt(t_prev) +
             " s (expected strictly increasing time)");
    t_prev = ts;
    g.t_log_ns = SecondsToNs(ts);
    g.t_ns = SecondsToNs(ts - o.latency_s);
    const double lat_deg = r.Number(lat), lon_deg = r.Number(lon);
    if (std::abs(lat_deg) > 90.0) r.Fail("lat_deg " + Fmt(lat_deg) + " outside [-90, 90]");
    if (std::abs(lat_deg) > 89.0)
      r.Fail("lat_deg " + Fmt(lat_deg) + ": polar flights are not supported");
    if (std::abs(lon_deg) > 360.0) r.Fail("lon_deg " + Fmt(lon_deg) + " outside [-360, 360]");
    g.lat_rad = units::DegToRad(lat_deg);
    g.lon_rad = units::DegToRad(lon_deg);
    g.h_m = r.Number(h);
    if (g.h_m < -1000.0 || g.h_m > 50000.0)
      r.Fail("height " + Fmt(g.h_m) + " m outside [-1000, 50000] m");
    g.v_n = Vec3(r.Number(ve), r.Number(vn), vu_sign * r.Number(vu));
    if (g.v_n.norm() > kMaxSpeedMps)
      r.Fail("speed " + Fmt(g.v_n.norm()) + " m/s is implausible (limit " + Fmt(kMaxSpeedMps) +
             " m/s): wrong unit or column?");
    // A sigma column may be empty (the YAML default applies); a given one must be in range:
    // a finite but absurd sigma (1e155) would overflow the filter's innovation covariance.
    g.sigma_v_mps = r.NumberOr(sv, o.sigma_v_mps);
    g.sigma_pos_m = r.NumberOr(sp, o.sigma_pos_m);
    if (!(g.sigma_v_mps > 0.0 && g.sigma_v_mps <= kMaxSigmaVMps))
      r.Fail("sigma_v_mps " + Fmt(g.sigma_v_mps) + " outside (0, " + Fmt(kMaxSigmaVMps) + "] m/s");
    if (!(g.sigma_pos_m > 0.0 && g.sigma_pos_m <= kMaxSigmaPosM))
      r.Fail("sigma_pos_m " + Fmt(g.sigma_pos_m) + " outside (0, " + Fmt(kMaxSigmaPosM) + "] m");
    out.push_back(g);
  }
  if (r.rows_read() == 0) throw InputError(path, "header only: expected GNSS data rows");
  if (out.empty()) throw InputError(path, "no usable GNSS rows");
  return out;
}

}  // namespace

std::vector<GnssSample> ReadGnss(const std::string& path, const GnssReadOptions& o) {
  if (o.format == "mat") {
    MatTable r(path, o.mat);
    return ReadGnssRows(r, path, o.mat.layout.empty() ? "canonical" : o.mat.layout, o);
  }
  CsvReader r(path);
  return ReadGnssRows(r, path, o.format, o);
}

void WriteGnss(const std::string& path, const std::vector<GnssSample>& gnss) {
  TextWriter w(path);
  w.Line(kGnssHeader);
  for (const GnssSample& g : gnss) {
    w.Printf("%.9f,%.10f,%.10f,%.4f,%.6f,%.6f,%.6f,%.6g,%.6g", NsToSeconds(g.t_log_ns),
             units::RadToDeg(g.lat_rad), units::RadToDeg(g.lon_rad), g.h_m, g.v_n.x(), g.v_n.y(),
             g.v_n.z(), g.sigma_v_mps, g.sigma_pos_m);
  }
  w.Close();
}

}  // namespace driftlab::io
