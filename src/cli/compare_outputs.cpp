#include "compare_outputs.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "batch_folder.h"
#include "driftlab/core/units.h"
#include "driftlab/harness/compare.h"
#include "driftlab/io/drift_io.h"
#include "driftlab/io/method_options.h"
#include "driftlab/io/text_writer.h"
#include "estimator_factory.h"
#include "report_figures.h"

namespace driftlab::cli {
namespace {

std::string Num(double v, const char* fmt = "%.6g") {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::string Cell(double v, const char* fmt) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

void WriteVelocityErrors(const std::string& path, const ComparisonResult& r) {
  io::TextWriter w(path);
  std::string head = "t_s,dv_e_before_mps,dv_n_before_mps";
  for (const auto& m : r.methods)
    head += ",dv_e_after_" + m.estimate.method + "_mps,dv_n_after_" + m.estimate.method + "_mps";
  w.Line(head);
  const auto& before = r.before.velocity_error;
  for (const auto& m : r.methods)
    if (m.after.velocity_error.size() != before.size())
      throw std::logic_error("re-runs saw different GNSS epochs");
  std::string line;
  char buf[64];
  for (size_t k = 0; k < before.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.6f", NsToSeconds(before[k].t_ns),
                  before[k].dv_e_mps, before[k].dv_n_mps);
    line = buf;
    for (const auto& m : r.methods) {
      std::snprintf(buf, sizeof buf, ",%.6f,%.6f", m.after.velocity_error[k].dv_e_mps,
                    m.after.velocity_error[k].dv_n_mps);
      line += buf;
    }
    w.Line(line);
  }
  w.Close();
}

void WriteOnboardBias(const std::string& path, const OnboardGyroBias& ob, TimeNs t0, TimeNs t1) {
  io::TextWriter w(path);
  w.Line("t_s,bias_x_deg_per_h,bias_y_deg_per_h,bias_z_deg_per_h");
  for (size_t k = 0; k < ob.t_ns.size(); k += 10) {  // 5 Hz is plenty for a figure
    if (ob.t_ns[k] < t0 || ob.t_ns[k] > t1) continue;
    const Vec3 b = ob.bias_b[k] * units::kRadPerSecToDegPerHour;
    w.Printf("%.3f,%.3f,%.3f,%.3f", NsToSeconds(ob.t_ns[k]), b.x(), b.y(), b.z());
  }
  w.Close();
}

void WriteEffectiveConfig(const std::string& path, const io::FlightSetup& setup) {
  const Flight& flight = setup.flight;
  YAML::Node n = YAML::LoadFile(flight.config_path);
  YAML::Node compare = n["compare"];
  compare["methods"] = setup.compare.methods;
  compare["transient_band_deg_per_h"] = setup.compare.transient_band_deg_per_h;
  YAML::Node ins = n["ins"];
  ins["vertical"] = flight.ins.vertical == VerticalMode::kDamped ? "damped" : "free";
  ins["vertical_time_constant_s"] = flight.ins.vertical_time_constant_s;
  ins["nav_rate_hz"] = flight.ins.nav_rate_hz;
  n["initial"]["t_s"] = NsToSeconds(flight.initial.t_ns);  // as snapped to the IMU
  // The flight model and every option of every method, defaults included.
  const FlightModel& m = flight.model;
  n["imu"]["grade"] = m.grade;
  n["imu"]["arw_deg_per_sqrt_h"] = m.arw_deg_per_sqrt_h;
  n["imu"]["vrw_mps_per_sqrt_h"] = m.vrw_mps_per_sqrt_h;
  n["imu"]["drift_sigma_deg_per_h"] = m.drift_sigma_deg_per_h;
  n["imu"]["accel_bias_sigma_mps2"] = m.accel_bias_sigma_mps2;
  n["imu"]["mounting_deg"] =
      std::vector<double>{m.mounting_deg.x(), m.mounting_deg.y(), m.mounting_deg.z()};
  n["initial"]["attitude_sigma_deg"] = m.attitude_sigma_deg;
  n["initial"]["heading_sigma_deg"] = m.heading_sigma_deg;
  n["initial"]["velocity_sigma_mps"] = m.velocity_sigma_mps;
  n["initial"]["position_sigma_m"] = m.position_sigma_m;
  n["gnss"]["lever_arm_b_m"] =
      std::vector<double>{m.lever_arm_b_m.x(), m.lever_arm_b_m.y(), m.lever_arm_b_m.z()};
  n["kalman"] = io::KalmanOptionsYaml(setup.kalman);
  n["compensation"] = io::CompensationOptionsYaml(setup.compensation);
  n["smoother"] = io::SmootherOptionsYaml(setup.smoother);
  // Paths as absolute, so that config.yaml loads as a flight file from where it is.
  namespace fs = std::filesystem;
  const fs::path base = fs::absolute(flight.config_path).parent_path();
  for (const char* section : {"imu", "gnss", "truth", "onboard_gyro_bias"})
    if (n[section] && n[section].IsMap() && n[section]["file"])
      n[section]["file"] =
          (base / n[section]["file"].as<std::string>()).lexically_normal().string();
  if (n["imu"]["onboard_bias_file"])
    n["imu"]["onboard_bias_file"] =
        (base / n["imu"]["onboard_bias_file"].as<std::string>()).lexically_normal().string();
  YAML::Emitter e;
  e << n;
  io::TextWriter w(path);
  w.Line("# Effective configuration of this run: the flight file " + flight.config_path +
         " with every value used, defaults included (it loads as a flight file).");
  w.Line(e.c_str());
  w.Close();
}

}  // namespace

std::string ResultsCsvHeader() {
  return "flight,method,drift_x_deg_per_h,drift_y_deg_per_h,drift_z_deg_per_h,sigma_x_deg_per_h,"
         "sigma_y_deg_per_h,sigma_z_deg_per_h,error_x_deg_per_h,error_y_deg_per_h,"
         "error_z_deg_per_h,rms_e_before_mps,rms_n_before_mps,rms_e_after_mps,rms_n_after_mps,"
         "transient_s,wall_s";
}

std::string ResultsCsvRow(const ResultRow& r) {
  std::string s = CsvField(r.flight) + "," + CsvField(r.method);
  for (const Vec3* v : {&r.drift_deg_per_h, &r.sigma_deg_per_h, &r.error_deg_per_h})
    for (int i = 0; i < 3; ++i) s += "," + Num((*v)(i));
  for (double x : {r.rms_e_before_mps, r.rms_n_before_mps, r.rms_e_after_mps, r.rms_n_after_mps,
                   r.transient_s, r.wall_s})
    s += "," + Num(x);
  return s;
}

CompareOutputs RunAndWriteComparison(const io::FlightSetup& setup, const std::string& dir,
                                     bool figures, bool progress) {
  const Flight& flight = setup.flight;
  std::vector<std::unique_ptr<DriftEstimator>> estimators;
  for (const std::string& m : setup.compare.methods) estimators.push_back(MakeEstimator(m, setup));

  ProgressFn fn;
  if (progress) {
    fn = [&flight](const std::string& step, int i, int n) {
      std::fprintf(stderr, "compare %s: [%d/%d] %s\n", flight.name.c_str(), i, n, step.c_str());
    };
  }
  if (progress) {
    for (const std::string& w : flight.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    for (const std::string& n : flight.model.notes) std::fprintf(stderr, "note: %s\n", n.c_str());
  }
  const ComparisonResult r = RunComparison(flight, estimators, setup.compare, fn);

  CompareOutputs out;
  Json& j = out.summary;
  j["flight"] = flight.name;
  j["duration_s"] = flight.DurationS();
  j["model"] = ModelJson(flight.model);
  j["gnss"] = GnssJson(flight);
  j["stationary"] = StationaryJson(flight);
  if (flight.truth_drift_b) j["truth_drift_deg_per_h"] = DegPerHour(*flight.truth_drift_b);
  Json methods, after;
  for (const MethodComparison& m : r.methods) {
    const std::string& name = m.estimate.method;
    Json mj = EstimateJson(m.estimate, flight);
    mj["transient_s"] = std::isfinite(m.transient_s) ? Json(m.transient_s) : Json(nullptr);
    methods[name] = mj;
    after[name] = StatsJson(m.after.stats);
    io::WriteDriftHistory(dir + "/drift_" + name + ".csv", m.estimate.history);
  }
  j["methods"] = methods;
  j["velocity_error"] = {{"before", StatsJson(r.before.stats)}, {"after", after}};
  if (flight.onboard_gyro_bias) {
    const OnboardGyroBias& ob = *flight.onboard_gyro_bias;
    // The onboard value at the end of the flight span, as an independent reference.
    size_t k = 0;
    while (k + 1 < ob.t_ns.size() && ob.t_ns[k + 1] <= flight.imu.back().t_ns) ++k;
    j["onboard_gyro_bias"] = {{"source", ob.label},
                              {"t_s", NsToSeconds(ob.t_ns[k])},
                              {"drift_deg_per_h", DegPerHour(ob.bias_b[k])}};
    WriteOnboardBias(dir + "/onboard_gyro_bias.csv", ob, flight.initial.t_ns,
                     flight.imu.back().t_ns);
  }
  if (!flight.warnings.empty()) j["warnings"] = flight.warnings;
  j["wall_s"] = r.wall_s;
  WriteVelocityErrors(dir + "/velocity_error.csv", r);
  WriteEffectiveConfig(dir + "/config.yaml", setup);

  // The one-screen table.
  std::string& t = out.table;
  char line[512];
  std::snprintf(line, sizeof line, "\n%s: %.0f s, %zu GNSS epochs, compare took %.2f s\n",
                flight.name.c_str(), flight.DurationS(), flight.gnss.size(), r.wall_s);
  t += line;
  t += "method         drift x/y/z [deg/h]            sigma x/y/z [deg/h]          ";
  t += flight.truth_drift_b ? "error x/y/z [deg/h]          " : "";
  t += "RMS dV E/N after [m/s]  transient   wall\n";
  std::snprintf(line, sizeof line, "%-14s %-30s %-28s %s%8.3f %8.3f\n", "(raw gyros)", "", "",
                flight.truth_drift_b ? "                             " : "",
                r.before.stats.rms_e_mps, r.before.stats.rms_n_mps);
  t += line;
  for (const MethodComparison& m : r.methods) {
    const Vec3 d = m.estimate.drift_b * units::kRadPerSecToDegPerHour;
    const Vec3 s = m.estimate.sigma_b * units::kRadPerSecToDegPerHour;
    auto tri = [](const Vec3& v, const char* f) {
      return Cell(v.x(), f) + " " + Cell(v.y(), f) + " " + Cell(v.z(), f);
    };
    std::string err;
    if (m.error_b) err = tri(*m.error_b * units::kRadPerSecToDegPerHour, "%8.4f");
    std::snprintf(line, sizeof line, "%-14s %-30s %-28s %s%8.3f %8.3f %9s s %5.2f s\n",
                  m.estimate.method.c_str(), tri(d, "%9.4f").c_str(), tri(s, "%8.4f").c_str(),
                  flight.truth_drift_b ? (err + "  ").c_str() : "", m.after.stats.rms_e_mps,
                  m.after.stats.rms_n_mps, Cell(m.transient_s, "%.0f").c_str(), m.estimate.wall_s);
    t += line;

    ResultRow row;
    row.flight = flight.name;
    row.method = m.estimate.method;
    row.drift_deg_per_h = d;
    row.sigma_deg_per_h = s;
    row.error_deg_per_h =
        m.error_b ? Vec3(*m.error_b * units::kRadPerSecToDegPerHour) : Vec3::Constant(kNaN);
    row.rms_e_before_mps = r.before.stats.rms_e_mps;
    row.rms_n_before_mps = r.before.stats.rms_n_mps;
    row.rms_e_after_mps = m.after.stats.rms_e_mps;
    row.rms_n_after_mps = m.after.stats.rms_n_mps;
    row.transient_s = m.transient_s;
    row.wall_s = m.estimate.wall_s;
    out.rows.push_back(row);
  }
  if (flight.onboard_gyro_bias) {
    t += "onboard EKF    " + j["onboard_gyro_bias"]["drift_deg_per_h"].dump() +
         " deg/h (reference, not truth)\n";
  }

  WriteJson(dir + "/summary.json", j);
  if (figures) {
    if (progress)
      std::fprintf(stderr, "compare %s: figures and report.html\n", flight.name.c_str());
    out.figures_note = DrawReport(dir);
    if (!out.figures_note.empty()) {
      j["figures"] = "skipped: " + out.figures_note;
      WriteJson(dir + "/summary.json", j);
    }
  }
  return out;
}

}  // namespace driftlab::cli
