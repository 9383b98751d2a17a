#include "driftlab/io/flight_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "driftlab/core/input_error.h"
#include "driftlab/core/units.h"
#include "driftlab/harness/gnss_latency.h"
#include "driftlab/ins/stationary_detector.h"
#include "driftlab/io/csv_reader.h"
#include "driftlab/io/flight_model_yaml.h"
#include "driftlab/io/gnss_reader.h"
#include "driftlab/io/gyro_course_check.h"
#include "driftlab/io/imu_reader.h"
#include "driftlab/io/input_file.h"
#include "driftlab/io/mat_columns_yaml.h"
#include "driftlab/io/method_options.h"
#include "driftlab/io/nav_io.h"
#include "driftlab/io/onboard_reader.h"
#include "driftlab/io/strict_yaml.h"
#include "driftlab/io/umn_thor_raw.h"

namespace driftlab {

namespace io {
namespace fs = std::filesystem;

namespace {

std::string Resolve(const std::string& yaml_path, const std::string& file) {
  fs::path p(file);
  if (p.is_absolute()) return p.string();
  return (fs::path(yaml_path).parent_path() / p).lexically_normal().string();
}

void CheckFile(YamlMap& m, const std::string& key, const std::string& path) {
  const std::string why = WhyNotRegularFile(path);
  if (!why.empty())
    m.Error(key, "file '" + path + "' " +
                     (why == "file does not exist" ? "does not exist" : "is " + why));
}

}  // namespace

FlightSetup LoadFlightSetup(const std::string& yaml_path, const LoadOptions& options) {
  const YAML::Node root = LoadYamlFile(yaml_path);
  auto errors = std::make_shared<YamlErrors>(yaml_path);
  YamlMap top(root, "", errors);

  FlightSetup setup;
  Flight& f = setup.flight;
  f.config_path = yaml_path;
  f.name = fs::path(yaml_path).stem().string();
  top.Get("name", &f.name);

  // --- imu ---
  YamlMap imu = top.Child("imu");
  std::string imu_file;
  ImuReadOptions imu_opt;
  imu.Require("file", &imu_file);
  imu.GetEnum("format", {"increments", "rates", "inertialnav_x8", "umn_thor", "mat"},
              &imu_opt.format);
  LoadMatColumns(imu, imu_opt.format, {"increments", "rates", "inertialnav_x8", "umn_thor"},
                 &imu_opt.mat);
  imu.GetEnum("axes", {"rfu", "frd", "flu"}, &imu_opt.axes);
  imu.Get("max_gap_s", &imu_opt.max_gap_s, Range::Positive(3600.0));
  std::string on_gap = "error";
  imu.GetEnum("on_gap", {"error", "split"}, &on_gap);
  imu_opt.allow_gaps = on_gap == "split";
  std::string unit_check = "error";
  imu.GetEnum("gyro_unit_check", {"error", "warn", "off"}, &unit_check);
  // umn_thor: the logged sensors have the onboard EKF's biases subtracted; restore the raw ones.
  bool restore_raw = imu_opt.format == "umn_thor";
  imu.Get("restore_raw", &restore_raw);
  std::string onboard_bias_file;
  imu.Get("onboard_bias_file", &onboard_bias_file);
  if (restore_raw && imu_opt.format != "umn_thor")
    imu.Error("restore_raw", "only the umn_thor format logs bias-compensated sensors");
  if (!top.Has("imu")) top.Error("imu", "missing required section");

  // --- gnss ---
  YamlMap gnss = top.Child("gnss");
  std::string gnss_file;
  GnssReadOptions gnss_opt;
  gnss.Require("file", &gnss_file);
  gnss.GetEnum("format", {"canonical", "inertialnav_x8", "umn_thor", "mat"}, &gnss_opt.format);
  LoadMatColumns(gnss, gnss_opt.format, {"canonical", "inertialnav_x8", "umn_thor"}, &gnss_opt.mat);
  // latency_s: a number, or auto (estimated from the data once the flight is loaded).
  bool latency_auto = false;
  if (gnss.node()["latency_s"] && gnss.node()["latency_s"].IsScalar() &&
      gnss.node()["latency_s"].Scalar() == "auto") {
    std::string ignored;
    gnss.Get("latency_s", &ignored);  // marks the key as read
    latency_auto = true;
  } else {
    gnss.Get("latency_s", &gnss_opt.latency_s, Range::Symmetric(10.0));
  }
  gnss.Get("sigma_v_mps", &gnss_opt.sigma_v_mps, Range::Positive(kMaxSigmaVMps));
  gnss.Get("sigma_pos_m", &gnss_opt.sigma_pos_m, Range::Positive(kMaxSigmaPosM));
  if (!top.Has("gnss")) top.Error("gnss", "missing required section");

  // --- truth (optional) ---
  std::string truth_file;
  if (top.Has("truth")) {
    YamlMap truth = top.Child("truth");
    truth.Get("file", &truth_file);
    Vec3 drift_deg_per_h;
    if (truth.Get("drift_deg_per_h", &drift_deg_per_h, Range::Symmetric(units::kMaxDriftDegPerH)))
      f.truth_drift_b = drift_deg_per_h * units::kDegPerHourToRadPerSec;
    truth.CheckUnknown();
  } else {
    top.Child("truth");
  }

  // --- onboard reference (optional, not truth) ---
  std::string onboard_file, onboard_format = "umn_thor_nav";
  {
    YamlMap ob = top.Child("onboard_gyro_bias");
    ob.Get("file", &onboard_file);
    ob.GetEnum("format", {"umn_thor_nav"}, &onboard_format);
    ob.CheckUnknown();
  }

  // --- initial ---
  YamlMap init = top.Child("initial");
  double t0_s = 0.0, lat_deg = 0.0, lon_deg = 0.0, h_m = 0.0;
  Vec3 v_enu = Vec3::Zero();
  double att_deg_roll = 0.0, att_deg_pitch = 0.0, att_deg_heading = 0.0;
  // Ranges (issue 11): the Earth model and the mechanization hold within them; polar flights
  // (|lat| > 89 deg) are not supported by the ENU error model.
  init.Require("t_s", &t0_s, Range::Symmetric(CsvReader::kMaxAbsTimeS));
  init.Require("lat_deg", &lat_deg, Range::Symmetric(89.0));
  init.Require("lon_deg", &lon_deg, Range::Symmetric(360.0));
  init.Require("h_m", &h_m, Range::Closed(-1000.0, 1.0e5));
  init.Require("v_enu_mps", &v_enu, Range::Symmetric(2000.0));
  init.Require("roll_deg", &att_deg_roll, Range::Symmetric(180.0));
  init.Require("pitch_deg", &att_deg_pitch, Range{-90.0, 90.0, true, true});
  init.Require("heading_deg", &att_deg_heading, Range::Symmetric(360.0));
  if (!top.Has("initial")) top.Error("initial", "missing required section");
  // The flight model: declared once, for every method.
  f.model = LoadFlightModel(imu, init, gnss);
  imu_opt.C_b_s = DcmFromEuler({units::DegToRad(f.model.mounting_deg.x()),
                                units::DegToRad(f.model.mounting_deg.y()),
                                units::DegToRad(f.model.mounting_deg.z())});
  imu.CheckUnknown();
  gnss.CheckUnknown();
  init.CheckUnknown();
  double end_t_s = std::numeric_limits<double>::infinity();
  top.Get("end_t_s", &end_t_s, Range::Symmetric(CsvReader::kMaxAbsTimeS));

  // --- ins ---
  YamlMap ins = top.Child("ins");
  std::string vertical = "damped";
  ins.GetEnum("vertical", {"damped", "free"}, &vertical);
  f.ins.vertical = vertical == "free" ? VerticalMode::kFree : VerticalMode::kDamped;
  ins.Get("vertical_time_constant_s", &f.ins.vertical_time_constant_s, Range::Positive(1.0e5));
  ins.Get("nav_rate_hz", &f.ins.nav_rate_hz, Range::Closed(1.0e-3, 1000.0));
  ins.CheckUnknown();
  std::string why;
  if (!f.ins.Validate(&why)) ins.Error("", why);

  // --- stationary segments ---
  {
    YamlMap st = top.Child("stationary");
    StationaryOptions& so = f.stationary;
    st.Get("detect", &so.detect);
    st.Get("window_s", &so.window_s, Range::Closed(0.05, 60.0));
    st.Get("gnss_speed_max_mps", &so.gnss_speed_max_mps, Range::Positive(100.0));
    st.Get("gyro_std_max_deg_per_s", &so.gyro_std_max_deg_per_s, Range::Positive(1000.0));
    st.Get("accel_std_max_mps2", &so.accel_std_max_mps2, Range::Positive(100.0));
    st.Get("min_duration_s", &so.min_duration_s, Range::Positive(1.0e5));
    st.Get("margin_s", &so.margin_s, Range::NonNegative(1.0e4));
    st.Get("zupt", &so.zupt);
    st.Get("zupt_sigma_mps", &so.zupt_sigma_mps, Range::Positive(10.0));
    st.Get("zupt_interval_s", &so.zupt_interval_s, Range::Closed(0.01, 60.0));
    st.CheckUnknown();
    if (!so.Validate(&why)) st.Error("", why);
  }

  bool compare_methods_given = false;
  // --- estimators ---
  {
    // Each method starts from the flight model; its own section overrides.
    YamlMap k = top.Child("kalman");
    setup.kalman = KalmanOptionsFor(f.model);
    LoadKalmanOptions(k, &setup.kalman);
    if (!setup.kalman.Validate(&why)) k.Error("", why);
    RecordMethodSources(k, setup.kalman, &f.model);
    YamlMap c = top.Child("compensation");
    LoadCompensationOptions(c, &setup.compensation);
    if (!setup.compensation.Validate(&why)) c.Error("", why);
    YamlMap s = top.Child("smoother");
    setup.smoother = SmootherOptionsFor(f.model);
    LoadSmootherOptions(s, &setup.smoother);
    if (!setup.smoother.Validate(&why)) s.Error("", why);
    RecordMethodSources(s, setup.smoother, &f.model);
  }
  {
    YamlMap c = top.Child("compare");
    compare_methods_given = c.Get("methods", &setup.compare.methods);
    if (compare_methods_given) {
      const std::vector<std::string>& known = MethodNames();
      for (const std::string& m : setup.compare.methods)
        if (std::find(known.begin(), known.end(), m) == known.end())
          c.Error("methods", "unknown method '" + m +
                                 "' (expected kalman|kalman_rts|compensation|smoother|static)");
      if (setup.compare.methods.empty()) c.Error("methods", "expected at least one method");
      for (size_t i = 0; i < setup.compare.methods.size(); ++i)
        for (size_t k = 0; k < i; ++k)
          if (setup.compare.methods[i] == setup.compare.methods[k])
            c.Error("methods", "method '" + setup.compare.methods[i] + "' is named twice");
    }
    c.Get("transient_band_deg_per_h", &setup.compare.transient_band_deg_per_h,
          Range::Positive(units::kMaxDriftDegPerH));
    if (!(setup.compare.transient_band_deg_per_h > 0.0))
      c.Error("transient_band_deg_per_h", "expected > 0");
    std::string validation;
    if (c.Get("validation", &validation)) {
      if (validation == "auto") {
        setup.compare.validation = ValidationMode::kAuto;
      } else if (validation == "heldout") {
        setup.compare.validation = ValidationMode::kHeldOut;
      } else if (validation == "none") {
        setup.compare.validation = ValidationMode::kNone;
      } else {
        c.Error("validation", "expected auto|heldout|none, got '" + validation + "'");
      }
    }
    c.Get("heldout_block_s", &setup.compare.heldout_block_s, Range::Positive(1e6));
    c.Get("heldout_folds", &setup.compare.heldout_folds, Range::Closed(2, 100));
    c.Get("heldout_burn_in_s", &setup.compare.heldout_burn_in_s, Range::NonNegative(1e7));
    if (!(setup.compare.heldout_block_s > 0.0)) c.Error("heldout_block_s", "expected > 0");
    c.CheckUnknown();
  }
  top.CheckUnknown();

  // Files exist?
  if (!imu_file.empty()) {
    imu_file = Resolve(yaml_path, imu_file);
    CheckFile(imu, "file", imu_file);
  }
  if (!gnss_file.empty()) {
    gnss_file = Resolve(yaml_path, gnss_file);
    CheckFile(gnss, "file", gnss_file);
  }
  if (!truth_file.empty()) {
    truth_file = Resolve(yaml_path, truth_file);
    CheckFile(top, "truth", truth_file);
  }
  if (!onboard_file.empty()) {
    onboard_file = Resolve(yaml_path, onboard_file);
    CheckFile(top, "onboard_gyro_bias", onboard_file);
  }
  bool onboard_already_subtracted = false;
  if (restore_raw) {
    if (onboard_bias_file.empty()) {
      // The UMN log keeps the EKF's output in nav.csv beside imu.csv.
      onboard_bias_file = (fs::path(imu_file).parent_path() / "nav.csv").string();
      f.model.notes.push_back(
          "imu: the raw sensors are restored with the onboard EKF's biases "
          "from " +
          onboard_bias_file + " (assumed: imu.onboard_bias_file not given)");
    } else {
      onboard_bias_file = Resolve(yaml_path, onboard_bias_file);
    }
    CheckFile(imu, "onboard_bias_file", onboard_bias_file);
  } else if (imu_opt.format == "umn_thor" ||
             (imu_opt.format == "mat" && imu_opt.mat.layout == "umn_thor")) {
    onboard_already_subtracted = true;
    f.warnings.push_back(imu_file +
                         ": imu.restore_raw: false: the gyros and accelerometers are "
                         "used as logged, with the onboard EKF's bias estimates already "
                         "subtracted (not the raw sensors)");
  }
  errors->ThrowIfAny();
  for (const std::string* p : std::initializer_list<const std::string*>{
           &yaml_path, &imu_file, &gnss_file, &truth_file, &onboard_file, &onboard_bias_file})
    if (!p->empty()) f.input_files.push_back(*p);

  // --- data ---
  f.gnss_latency_s = gnss_opt.latency_s;
  ImuLog log = ReadImu(imu_file, imu_opt);
  if (restore_raw) {
    const std::string axes = imu_opt.axes.empty() ? "frd" : imu_opt.axes;
    const RawRestoreReport raw =
        RestoreThorRawSensors(imu_file, onboard_bias_file, imu_opt.C_b_s * AxesToRfu(axes), &log);
    char line[400];
    std::snprintf(line, sizeof line,
                  "imu: the onboard EKF's biases added back from %.2f s on (%ld frames): on the "
                  "raw sensors' grid (0.05 deg/s, 0.03268 m/s^2) the logged gyros are in %.1f %% "
                  "of frames, the restored in %.1f %%; the accelerometers %.1f %% and %.1f %%",
                  raw.ekf_start_s, raw.frames, 100 * raw.gyro_on_grid_logged,
                  100 * raw.gyro_on_grid_restored, 100 * raw.accel_on_grid_logged,
                  100 * raw.accel_on_grid_restored);
    f.model.notes.push_back(line);
    if (raw.gyro_on_grid_restored < 0.9 && raw.gyro_on_grid_logged > raw.gyro_on_grid_restored)
      f.warnings.push_back(imu_file +
                           ": the logged gyros are on the raw sensors' grid more often "
                           "than the restored ones: this log may be raw already "
                           "(imu.restore_raw: false)");
  }
  std::vector<GnssSample> gnss_all = ReadGnss(gnss_file, gnss_opt);
  if (!truth_file.empty() && options.truth_trajectory)
    f.truth = ReadNav(truth_file,
                      std::isfinite(end_t_s) ? SecondsToNs(end_t_s) : log.samples.back().t_ns);
  if (!onboard_file.empty())
    f.onboard_gyro_bias = ReadOnboardGyroBias(onboard_file, onboard_format);
  f.onboard_gyro_bias->already_subtracted = onboard_already_subtracted;

  // Snap the start to the last IMU stamp at or before initial.t_s.
  const TimeNs t0_req = SecondsToNs(t0_s);
  const TimeNs tol = 1000;  // 1 us
  TimeNs t0 = log.t_start_ns;
  // The IMU time convention: a first row at or before initial.t_s only opens the log; a first
  // row after it, by at most imu.max_gap_s, is the increment over (initial.t_s, its t_s].
  bool first_row_is_increment = false;
  if (t0_req + tol < log.t_start_ns) {
    const double lead_s = DtSeconds(t0_req, log.t_start_ns);
    if (lead_s > imu_opt.max_gap_s)
      throw InputError(yaml_path, "initial.t_s = " + std::to_string(t0_s) +
                                      " s is before the IMU log starts (" +
                                      std::to_string(NsToSeconds(log.t_start_ns)) +
                                      " s) by more than imu.max_gap_s");
    first_row_is_increment = true;
    t0 = t0_req;
  }
  auto first_after = std::upper_bound(log.samples.begin(), log.samples.end(), t0_req + tol,
                                      [](TimeNs t, const ImuSample& s) { return t < s.t_ns; });
  if (first_after != log.samples.begin()) t0 = std::prev(first_after)->t_ns;
  TimeNs t_end = std::isfinite(end_t_s) ? SecondsToNs(end_t_s) : log.samples.back().t_ns;
  for (const ImuLog::Gap& gap : log.gaps)
    if (gap.from_ns <= t0_req && t0_req < gap.to_ns)
      throw InputError(imu_file + ":" + std::to_string(gap.line),
                       "initial.t_s falls inside an IMU gap; start after it");
  // imu.on_gap: split: keep the part from the initial time up to the first gap after it.
  for (const ImuLog::Gap& gap : log.gaps) {
    if (gap.from_ns < t0_req || gap.from_ns >= t_end) continue;
    f.warnings.push_back(imu_file + ":" + std::to_string(gap.line) + ": IMU gap of " +
                         std::to_string(DtSeconds(gap.from_ns, gap.to_ns)) +
                         " s; the flight is split there and only the part up to " +
                         std::to_string(NsToSeconds(gap.from_ns)) +
                         " s is used (imu.on_gap: split)");
    t_end = gap.from_ns;
    break;
  }
  // The samples kept are moved out of the log, not copied: one copy of the flight in memory.
  log.samples.erase(std::find_if(first_after, log.samples.end(),
                                 [&](const ImuSample& s) { return s.t_ns > t_end; }),
                    log.samples.end());
  log.samples.erase(log.samples.begin(), first_after);
  if (first_row_is_increment) {
    ImuSample first;
    first.t_ns = log.t_start_ns;
    const double dt = DtSeconds(t0, first.t_ns);
    first.dtheta_b = log.rates ? Vec3(log.first_a * dt) : log.first_a;
    first.dvel_b = log.rates ? Vec3(log.first_b * dt) : log.first_b;
    log.samples.insert(log.samples.begin(), first);
    f.model.notes.push_back("imu: the first row (t = " + std::to_string(NsToSeconds(first.t_ns)) +
                            " s) is the increment from initial.t_s (" + std::to_string(t0_s) +
                            " s) on: the log starts after the initial state");
  }
  f.imu = std::move(log.samples);
  if (f.imu.size() < 2)
    throw InputError(yaml_path, "no IMU samples between initial.t_s and end_t_s");

  const auto in_span = [&](const GnssSample& g) {
    return g.t_ns > t0 && g.t_ns <= f.imu.back().t_ns;
  };
  // Exactly as many as kept: the flight holds them to the end of the run (a doubling vector's
  // slack would be 13 MB at 10 hours of 10-Hz GNSS).
  f.gnss.reserve(static_cast<size_t>(std::count_if(gnss_all.begin(), gnss_all.end(), in_span)));
  for (const GnssSample& g : gnss_all)
    if (in_span(g)) f.gnss.push_back(g);
  if (f.gnss.empty()) {
    throw InputError(gnss_file, "GNSS has no overlap with the IMU time span [" +
                                    std::to_string(NsToSeconds(t0)) + ", " +
                                    std::to_string(NsToSeconds(f.imu.back().t_ns)) +
                                    "] s (after latency " + std::to_string(gnss_opt.latency_s) +
                                    " s)");
  }
  std::stable_sort(f.gnss.begin(), f.gnss.end(),
                   [](const GnssSample& a, const GnssSample& b) { return a.t_ns < b.t_ns; });

  // Gyro unit: rotation about the vertical against the GNSS course change (imu.gyro_unit_check).
  if (unit_check != "off") {
    const GyroCourseFit fit = FitGyroToGnssCourse(f.imu, f.gnss);
    char what[320];
    std::snprintf(
        what, sizeof what,
        "the gyros turn %.3g times the GNSS course change (+/- %.2g, over %d turning windows, "
        "%.0f deg of course change; expected about 1)",
        fit.gain, fit.gain_sigma, fit.turning_windows, units::RadToDeg(fit.course_change_rad));
    if (fit.conclusive && fit.gain > kGyroCourseDegPerSecGain) {
      const std::string msg = std::string(what) +
                              ": likely deg/s where rad/s is declared (imu.gyro_unit_check: warn "
                              "or off to load anyway)";
      if (unit_check == "error") throw InputError(imu_file, msg);
      f.warnings.push_back(imu_file + ": " + msg);
    } else if (fit.conclusive && (fit.gain < 0.3 || fit.gain > 3.0)) {
      f.warnings.push_back(imu_file + ": " + what + ": check imu.axes and the gyro unit");
    }
    // Straight flights: a rate no sensor of the declared grade has while the course is steady.
    const double limit_deg_per_s =
        std::max(kGyroSteadyRateFloorDegPerS,
                 kGyroSteadyRatePriorSigmas * f.model.drift_sigma_deg_per_h / 3600.0);
    if (fit.steady_windows >= kGyroSteadyMinWindows &&
        units::RadToDeg(fit.steady_rate_radps) > limit_deg_per_s) {
      char msg[480];
      std::snprintf(msg, sizeof msg,
                    "gyro unit check: while the GNSS course is steady (%d windows of 5 s) the "
                    "gyros turn at %.3g deg/s (median), more than the %.3g deg/s any %s-grade "
                    "sensor's bias and the attitude motion of straight flight explain: the gyro "
                    "column is in another unit or scaled (imu.gyro_unit_check: warn or off to "
                    "load anyway)",
                    fit.steady_windows, units::RadToDeg(fit.steady_rate_radps), limit_deg_per_s,
                    f.model.grade.c_str());
      if (unit_check == "error") throw InputError(imu_file, msg);
      f.warnings.push_back(imu_file + ": " + msg);
    }
  }

  EulerAngles att;
  att.roll_rad = units::DegToRad(att_deg_roll);
  att.pitch_rad = units::DegToRad(att_deg_pitch);
  att.heading_rad = units::DegToRad(att_deg_heading);
  f.initial = MakeNavState(t0, units::DegToRad(lat_deg), units::DegToRad(lon_deg), h_m, v_enu, att);

  // gnss.latency_s: auto: the latency that best explains the filter's innovations.
  if (latency_auto) {
    const LatencyEstimate lat = EstimateGnssLatency(f, gnss_all, setup.kalman);
    char line[400];
    if (lat.ok) {
      ApplyGnssLatency(&f, gnss_all, lat.latency_s);
      f.gnss_latency_sigma_s = lat.sigma_s;
      f.gnss_latency_source = "auto";
      std::snprintf(line, sizeof line,
                    "gnss.latency_s: auto: %.3f +/- %.3f s from the Kalman filter's innovations "
                    "(mean NIS %.2f at 0 s, %.2f at the estimate; %d filter runs); every method "
                    "uses it",
                    lat.latency_s, lat.sigma_s, lat.nis_mean_at_zero, lat.nis_mean_at_estimate,
                    lat.runs);
      f.model.notes.push_back(line);
    } else {
      f.gnss_latency_source = "auto (not determined: 0 used)";
      f.warnings.push_back(gnss_file + ": gnss.latency_s: auto: not determined (" + lat.reason +
                           "); 0 s is used");
    }
  }

  // Stationary segments: the static method joins a comparison that names no methods.
  const std::vector<StationarySegment> still = DetectStationarySegments(f);
  if (!still.empty()) {
    double total_s = 0.0;
    std::string list;
    for (const StationarySegment& sg : still) {
      total_s += sg.DurationS();
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s%.1f-%.1f s", list.empty() ? "" : ", ",
                    NsToSeconds(sg.from_ns), NsToSeconds(sg.to_ns));
      list += buf;
    }
    char line[160];
    std::snprintf(line, sizeof line, "stationary: %zu segments, %.0f s in all (", still.size(),
                  total_s);
    f.model.notes.push_back(
        line + list + ")" +
        (f.stationary.zupt ? "; zero-velocity updates in the Kalman filter and the factor graph"
                           : ""));
    if (!compare_methods_given) {
      setup.compare.methods.push_back("static");
      f.model.notes.push_back(
          "compare: the static method joins the comparison (stationary "
          "segments; compare.methods to choose)");
    }
  }
  return setup;
}

Flight LoadFlight(const std::string& yaml_path, const LoadOptions& options) {
  return LoadFlightSetup(yaml_path, options).flight;
}

}  // namespace io
}  // namespace driftlab
