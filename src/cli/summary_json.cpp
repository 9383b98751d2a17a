#include "summary_json.h"

#include <cmath>

#include "driftlab/core/units.h"
#include "driftlab/ins/stationary_detector.h"
#include "driftlab/io/text_writer.h"

namespace driftlab::cli {

Json Number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

Json DegPerHour(const Vec3& v) {
  Json a = Json::array();
  for (int i = 0; i < 3; ++i) a.push_back(Number(v(i) * units::kRadPerSecToDegPerHour));
  return a;
}

Json StatsJson(const VelocityErrorStats& s) {
  return {{"rms_e_mps", s.rms_e_mps},
          {"rms_n_mps", s.rms_n_mps},
          {"max_e_mps", s.max_e_mps},
          {"max_n_mps", s.max_n_mps}};
}

Json EstimateJson(const DriftEstimate& e, const Flight& flight) {
  Json j;
  j["drift_deg_per_h"] = DegPerHour(e.drift_b);
  j["sigma_deg_per_h"] = DegPerHour(e.sigma_b);
  if (flight.truth_drift_b) j["error_deg_per_h"] = DegPerHour(e.drift_b - *flight.truth_drift_b);
  j["wall_s"] = e.wall_s;
  Json d;
  d["gnss_epochs"] = e.diagnostics.gnss_epochs;
  d["updates"] = e.diagnostics.updates;
  d["rejected"] = e.diagnostics.rejected;
  for (const auto& [k, v] : e.diagnostics.figures) d[k] = Number(v);
  j["diagnostics"] = d;
  if (e.has_initial_error) {
    j["initial_attitude_error_deg"] = {e.initial_phi_n.x() * units::kRadToDeg,
                                       e.initial_phi_n.y() * units::kRadToDeg,
                                       e.initial_phi_n.z() * units::kRadToDeg};
  }
  if (!e.diagnostics.notes.empty()) j["notes"] = e.diagnostics.notes;
  if (!e.summary.empty()) j["summary"] = e.summary;
  return j;
}

void WriteJson(const std::string& path, const Json& j) {
  io::TextWriter w(path);
  w.Line(j.dump(2));
  w.Close();
}

Json ModelJson(const FlightModel& m) {
  Json j;
  j["grade"] = m.grade;  // the preset of every value that names "grade" or "default" as source
  Json values = Json::object();
  for (const ModelEntry& e : m.entries) values[e.key] = {{"value", e.value}, {"source", e.source}};
  j["values"] = values;
  j["notes"] = m.notes;
  return j;
}

Json GnssJson(const Flight& f) {
  Json j;
  j["latency_s"] = f.gnss_latency_s;
  if (f.gnss_latency_source == "auto") j["latency_sigma_s"] = f.gnss_latency_sigma_s;
  j["latency_source"] = f.gnss_latency_source;
  j["epochs"] = f.gnss.size();
  return j;
}

Json StationaryJson(const Flight& f) {
  Json segments = Json::array();
  for (const StationarySegment& s : DetectStationarySegments(f))
    segments.push_back({{"from_s", NsToSeconds(s.from_ns)}, {"to_s", NsToSeconds(s.to_ns)}});
  return {{"segments", segments}, {"zupt", f.stationary.zupt}};
}

}  // namespace driftlab::cli
