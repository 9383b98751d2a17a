#include "driftlab/io/scenario_loader.h"

#include <cmath>
#include <stdexcept>

#include "driftlab/core/units.h"
#include "driftlab/io/strict_yaml.h"

namespace driftlab::io {
namespace {
// Accepted ranges (issue 11): every period is a whole number of nanoseconds well above 0, and a
// scenario cannot ask for more samples than fit in memory.
constexpr double kMaxRateHz = 10000.0;
constexpr double kMaxDurationS = 1.0e6;
constexpr double kMaxImuSamples = 5.0e7;  // 2.8 GB of increments
}  // namespace

sim::Scenario LoadScenario(const std::string& path) {
  using namespace sim;
  const YAML::Node root = LoadYamlFile(path);
  auto errors = std::make_shared<YamlErrors>(path);
  YamlMap top(root, "", errors);
  Scenario s;
  s.source_path = path;
  top.Get("name", &s.name);
  long seed = static_cast<long>(s.seed);
  if (top.Get("seed", &seed, Range::Closed(0, 9.0e15))) s.seed = static_cast<std::uint64_t>(seed);
  top.Get("truth_rate_hz", &s.truth_rate_hz, Range::Closed(1.0e-3, kMaxRateHz));

  YamlMap start = top.Child("start");
  start.Require("lat_deg", &s.profile.lat_deg, Range::Symmetric(89.0));
  start.Require("lon_deg", &s.profile.lon_deg, Range::Symmetric(360.0));
  start.Require("h_m", &s.profile.h_m, Range::Closed(-1000.0, 1.0e5));
  start.Require("speed_mps", &s.profile.speed_mps, Range::Closed(0.0, 2000.0));
  start.Get("heading_deg", &s.profile.heading_deg, Range::Symmetric(360.0));
  start.CheckUnknown();

  YamlMap imu = top.Child("imu");
  imu.Get("rate_hz", &s.imu.rate_hz, Range::Closed(1.0, kMaxRateHz));
  imu.Get("gyro_drift_deg_per_h", &s.imu.gyro_drift_deg_per_h,
          Range::Symmetric(units::kMaxDriftDegPerH));
  imu.Get("arw_deg_per_sqrt_h", &s.imu.arw_deg_per_sqrt_h, Range::NonNegative(100.0));
  imu.Get("gyro_bias_instability_deg_per_h", &s.imu.gyro_bias_instability_deg_per_h,
          Range::NonNegative(units::kMaxDriftDegPerH));
  imu.Get("gyro_bias_tau_s", &s.imu.gyro_bias_tau_s, Range::Positive(1.0e7));
  imu.Get("gyro_scale_factor_ppm", &s.imu.gyro_scale_factor_ppm, Range::Symmetric(1.0e5));
  imu.Get("accel_bias_mps2", &s.imu.accel_bias_mps2, Range::Symmetric(10.0));
  imu.Get("vrw_mps_per_sqrt_h", &s.imu.vrw_mps_per_sqrt_h, Range::NonNegative(100.0));
  imu.Get("accel_scale_factor_ppm", &s.imu.accel_scale_factor_ppm, Range::Symmetric(1.0e5));
  imu.CheckUnknown();

  YamlMap gnss = top.Child("gnss");
  gnss.Get("rate_hz", &s.gnss.rate_hz, Range::Closed(1.0e-3, kMaxRateHz));
  gnss.Get("sigma_v_mps", &s.gnss.sigma_v_mps, Range::Positive(100.0));
  gnss.Get("sigma_pos_m", &s.gnss.sigma_pos_m, Range::NonNegative(1.0e5));
  gnss.Get("latency_s", &s.gnss.latency_s, Range::Symmetric(10.0));
  gnss.Get("outlier_fraction", &s.gnss.outlier_fraction, Range::Closed(0.0, 0.5));
  gnss.Get("outlier_mps", &s.gnss.outlier_mps, Range::NonNegative(1000.0));
  gnss.Get("lever_arm_b_m", &s.gnss.lever_arm_b_m, Range::Symmetric(100.0));
  for (YamlMap& o : gnss.ChildList("outages")) {
    Outage out;
    o.Require("start_s", &out.start_s, Range::Closed(0.0, kMaxDurationS));
    o.Require("duration_s", &out.duration_s, Range::NonNegative(kMaxDurationS));
    o.CheckUnknown();
    s.gnss.outages.push_back(out);
  }
  gnss.CheckUnknown();

  for (YamlMap& m : top.ChildList("segments")) {
    Segment seg;
    std::string type;
    m.Require("type", &type);
    m.Get("ramp_s", &seg.ramp_s, Range::Positive(1.0e4));
    if (type == "straight") {
      seg.type = Segment::Type::kStraight;
      m.Require("duration_s", &seg.duration_s, Range::Positive(kMaxDurationS));
    } else if (type == "turn") {
      seg.type = Segment::Type::kTurn;
      m.Require("angle_deg", &seg.angle_deg, Range::Symmetric(1.0e5));
      m.Get("rate_deg_s", &seg.rate_deg_s, Range::Positive(100.0));
    } else if (type == "climb") {
      seg.type = Segment::Type::kClimb;
      m.Require("height_m", &seg.height_m, Range::Symmetric(1.0e5));
      m.Get("rate_mps", &seg.rate_mps, Range::Positive(1000.0));
    } else if (type == "speed") {
      seg.type = Segment::Type::kSpeed;
      m.Require("to_mps", &seg.to_mps, Range::Closed(0.0, 2000.0));
      m.Get("accel_mps2", &seg.accel_mps2, Range::Positive(100.0));
    } else if (!type.empty()) {
      m.Error("type", "expected one of straight|turn|climb|speed, got '" + type + "'");
    }
    m.CheckUnknown();
    s.profile.segments.push_back(seg);
  }
  if (s.profile.segments.empty()) top.Error("segments", "expected at least one segment");
  top.CheckUnknown();
  double duration_s = 0.0;
  if (errors->empty()) {
    try {
      duration_s = s.profile.DurationS();
    } catch (const std::invalid_argument& e) {
      top.Error("segments", e.what());
    }
  }
  if (errors->empty()) {
    // The simulator steps in whole IMU periods and decimates to the GNSS and truth epochs.
    const TimeNs imu_dt_ns = SecondsToNs(1.0 / s.imu.rate_hz);
    if (SecondsToNs(1.0 / s.gnss.rate_hz) % imu_dt_ns != 0)
      gnss.Error("rate_hz", "the GNSS period must be a whole number of IMU periods (imu.rate_hz " +
                                std::to_string(s.imu.rate_hz) + ")");
    if (SecondsToNs(1.0 / s.truth_rate_hz) % imu_dt_ns != 0)
      top.Error("truth_rate_hz", "the truth period must be a whole number of IMU periods");
    const double samples = duration_s * s.imu.rate_hz;
    if (!(samples <= kMaxImuSamples))
      top.Error("segments", "the profile lasts " + std::to_string(duration_s) +
                                " s: at imu.rate_hz that is more than " +
                                std::to_string(static_cast<long>(kMaxImuSamples)) +
                                " IMU samples (shorten it or lower the rate)");
  }
  errors->ThrowIfAny();
  return s;
}

}  // namespace driftlab::io
