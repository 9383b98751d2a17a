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

/// The prediction errors of every held-out row at the withheld epochs (NaN-free rows only):
/// t_s, fold, block, then dv_e/dv_n per row.
void WriteHeldOut(const std::string& path, const HeldOutValidation& v, const Flight& flight) {
  io::TextWriter w(path);
  std::string head = "t_s,fold,block";
  for (const HeldOutRow& r : v.rows) head += ",dv_e_" + r.name + "_mps,dv_n_" + r.name + "_mps";
  w.Line(head);
  // Every row scores the same withheld epochs (a failed fold leaves its rows empty there).
  std::vector<size_t> next(v.rows.size(), 0);
  for (size_t k = 0; k < flight.gnss.size(); ++k) {
    if (v.plan.fold_of_epoch[k] < 0) continue;
    const TimeNs t = flight.gnss[k].t_ns;
    std::string line = Num(NsToSeconds(t), "%.3f") + "," + std::to_string(v.plan.fold_of_epoch[k]) +
                       "," + std::to_string(v.plan.block_of_epoch[k]);
    bool any = false;
    for (size_t i = 0; i < v.rows.size(); ++i) {
      const auto& e = v.rows[i].errors;
      while (next[i] < e.size() && e[next[i]].t_ns < t) ++next[i];
      if (next[i] < e.size() && e[next[i]].t_ns == t) {
        line += "," + Num(e[next[i]].dv_e_mps, "%.4f") + "," + Num(e[next[i]].dv_n_mps, "%.4f");
        any = true;
      } else {
        line += ",,";
      }
    }
    if (any) w.Line(line);
  }
  w.Close();
}

Json HeldOutJson(const HeldOutValidation& v) {
  Json j;
  if (!v.ran) {
    j["method"] = nullptr;
    if (!v.skipped.empty()) j["skipped"] = v.skipped;
    return j;
  }
  j["method"] = "heldout";
  j["block_s"] = v.options.block_s;
  j["folds"] = v.options.folds;
  j["burn_in_s"] = v.options.burn_in_s;
  j["blocks"] = v.plan.blocks;
  Json rows = Json::object();
  for (const HeldOutRow& r : v.rows) {
    Json rj;
    rj["rms_e_mps"] = Number(r.rms_e_mps);
    rj["rms_n_mps"] = Number(r.rms_n_mps);
    rj["rms_h_mps"] = Number(r.rms_h_mps);
    rj["epochs"] = r.epochs;
    rj["jackknife_sigma_deg_per_h"] = DegPerHour(r.jackknife_sigma_b);
    Json folds = Json::array();
    for (size_t f = 0; f < r.drift_per_fold_b.size(); ++f)
      folds.push_back(r.fold_failure.size() > f && !r.fold_failure[f].empty()
                          ? Json(nullptr)
                          : DegPerHour(r.drift_per_fold_b[f]));
    rj["fold_drift_deg_per_h"] = folds;
    Json failures = Json::array();
    for (const std::string& f : r.fold_failure)
      if (!f.empty()) failures.push_back(f);
    if (!failures.empty()) rj["fold_failures"] = failures;
    const PairedComparison& p = r.paired;
    rj["paired_vs_best"] = {{"best", p.best},
                            {"blocks", p.blocks},
                            {"mean_log_mse_ratio", Number(p.mean_log_mse_ratio)},
                            {"se_log_mse_ratio", Number(p.se_log_mse_ratio)},
                            {"t", Number(p.t)},
                            {"significantly_worse", p.significantly_worse}};
    rows[r.name] = rj;
  }
  j["heldout"] = rows;
  return j;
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
  compare["validation"] = setup.compare.validation == ValidationMode::kHeldOut ? "heldout"
                          : setup.compare.validation == ValidationMode::kNone  ? "none"
                                                                               : "auto";
  compare["heldout_block_s"] = setup.compare.heldout_block_s;
  compare["heldout_folds"] = setup.compare.heldout_folds;
  compare["heldout_burn_in_s"] = setup.compare.heldout_burn_in_s;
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
  CompareOptions options = setup.compare;
  options.heldout_alignment = setup.kalman;  // re-alignment with the flight's own filter
  const ComparisonResult r = RunComparison(flight, estimators, options, fn);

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
    mj["verdict"] = VerdictName(m.verdict.level);
    mj["verdict_reasons"] = m.verdict.reasons;
    if (m.verdict.level != VerdictLevel::kOk) ++out.not_ok;
    if (m.verdict.level != VerdictLevel::kOk) out.not_ok_methods.push_back(name);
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
  j["validation"] = HeldOutJson(r.validation);
  if (r.validation.ran) WriteHeldOut(dir + "/heldout.csv", r.validation, flight);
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
  t += "RMS dV E/N after [m/s]  transient   wall  verdict\n";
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
    std::snprintf(line, sizeof line, "%-14s %-30s %-28s %s%8.3f %8.3f %9s s %5.2f s  %s\n",
                  m.estimate.method.c_str(), tri(d, "%9.4f").c_str(), tri(s, "%8.4f").c_str(),
                  flight.truth_drift_b ? (err + "  ").c_str() : "", m.after.stats.rms_e_mps,
                  m.after.stats.rms_n_mps, Cell(m.transient_s, "%.0f").c_str(), m.estimate.wall_s,
                  VerdictName(m.verdict.level));
    t += line;
    for (const std::string& why : m.verdict.reasons) t += "    " + why + "\n";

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
  if (r.validation.ran) {
    std::snprintf(line, sizeof line,
                  "held-out GNSS (%d blocks of %.0f s in %d folds after %.0f s): horizontal RMS "
                  "of the coasts [m/s], fold spread of the drift x/y/z [deg/h]\n",
                  r.validation.plan.blocks, r.validation.options.block_s,
                  r.validation.options.folds, r.validation.options.burn_in_s);
    t += line;
    for (const HeldOutRow& h : r.validation.rows) {
      const Vec3 jk = h.jackknife_sigma_b * units::kRadPerSecToDegPerHour;
      std::snprintf(line, sizeof line, "  %-12s %8s  %8s %8s %8s  %s\n", h.name.c_str(),
                    Cell(h.rms_h_mps, "%.3f").c_str(), Cell(jk.x(), "%.3g").c_str(),
                    Cell(jk.y(), "%.3g").c_str(), Cell(jk.z(), "%.3g").c_str(),
                    HeldOutVerdict(h).c_str());
      t += line;
    }
  } else if (!r.validation.skipped.empty()) {
    t += "held-out GNSS validation skipped: " + r.validation.skipped + "\n";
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
