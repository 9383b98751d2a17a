#include "driftlab/sim/scenario.h"

#include "driftlab/io/strict_yaml.h"

namespace driftlab::sim {

Scenario LoadScenario(const std::string& path) {
  const YAML::Node root = io::LoadYamlFile(path);
  auto errors = std::make_shared<io::YamlErrors>(path);
  io::YamlMap top(root, "", errors);
  Scenario s;
  s.source_path = path;
  top.Get("name", &s.name);
  long seed = static_cast<long>(s.seed);
  if (top.Get("seed", &seed)) s.seed = static_cast<std::uint64_t>(seed);
  top.Get("truth_rate_hz", &s.truth_rate_hz);

  io::YamlMap start = top.Child("start");
  start.Require("lat_deg", &s.profile.lat_deg);
  start.Require("lon_deg", &s.profile.lon_deg);
  start.Require("h_m", &s.profile.h_m);
  start.Require("speed_mps", &s.profile.speed_mps);
  start.Get("heading_deg", &s.profile.heading_deg);
  start.CheckUnknown();

  io::YamlMap imu = top.Child("imu");
  imu.Get("rate_hz", &s.imu.rate_hz);
  imu.Get("gyro_drift_deg_per_h", &s.imu.gyro_drift_deg_per_h);
  imu.Get("arw_deg_per_sqrt_h", &s.imu.arw_deg_per_sqrt_h);
  imu.Get("gyro_bias_instability_deg_per_h", &s.imu.gyro_bias_instability_deg_per_h);
  imu.Get("gyro_bias_tau_s", &s.imu.gyro_bias_tau_s);
  imu.Get("gyro_scale_factor_ppm", &s.imu.gyro_scale_factor_ppm);
  imu.Get("accel_bias_mps2", &s.imu.accel_bias_mps2);
  imu.Get("vrw_mps_per_sqrt_h", &s.imu.vrw_mps_per_sqrt_h);
  imu.Get("accel_scale_factor_ppm", &s.imu.accel_scale_factor_ppm);
  if (!(s.imu.rate_hz > 0.0)) imu.Error("rate_hz", "expected > 0");
  if (!(s.imu.gyro_bias_tau_s > 0.0)) imu.Error("gyro_bias_tau_s", "expected > 0");
  imu.CheckUnknown();

  io::YamlMap gnss = top.Child("gnss");
  gnss.Get("rate_hz", &s.gnss.rate_hz);
  gnss.Get("sigma_v_mps", &s.gnss.sigma_v_mps);
  gnss.Get("sigma_pos_m", &s.gnss.sigma_pos_m);
  gnss.Get("latency_s", &s.gnss.latency_s);
  gnss.Get("outlier_fraction", &s.gnss.outlier_fraction);
  gnss.Get("outlier_mps", &s.gnss.outlier_mps);
  for (io::YamlMap& o : gnss.ChildList("outages")) {
    Outage out;
    o.Require("start_s", &out.start_s);
    o.Require("duration_s", &out.duration_s);
    o.CheckUnknown();
    s.gnss.outages.push_back(out);
  }
  if (!(s.gnss.rate_hz > 0.0)) gnss.Error("rate_hz", "expected > 0");
  if (!(s.gnss.sigma_v_mps > 0.0)) gnss.Error("sigma_v_mps", "expected > 0");
  if (s.gnss.outlier_fraction < 0.0 || s.gnss.outlier_fraction > 0.5)
    gnss.Error("outlier_fraction", "expected a value in [0, 0.5]");
  gnss.CheckUnknown();

  for (io::YamlMap& m : top.ChildList("segments")) {
    Segment seg;
    std::string type;
    m.Require("type", &type);
    m.Get("ramp_s", &seg.ramp_s);
    if (type == "straight") {
      seg.type = Segment::Type::kStraight;
      m.Require("duration_s", &seg.duration_s);
    } else if (type == "turn") {
      seg.type = Segment::Type::kTurn;
      m.Require("angle_deg", &seg.angle_deg);
      m.Get("rate_deg_s", &seg.rate_deg_s);
    } else if (type == "climb") {
      seg.type = Segment::Type::kClimb;
      m.Require("height_m", &seg.height_m);
      m.Get("rate_mps", &seg.rate_mps);
    } else if (type == "speed") {
      seg.type = Segment::Type::kSpeed;
      m.Require("to_mps", &seg.to_mps);
      m.Get("accel_mps2", &seg.accel_mps2);
    } else if (!type.empty()) {
      m.Error("type", "expected one of straight|turn|climb|speed, got '" + type + "'");
    }
    m.CheckUnknown();
    s.profile.segments.push_back(seg);
  }
  if (s.profile.segments.empty()) top.Error("segments", "expected at least one segment");
  top.CheckUnknown();
  errors->ThrowIfAny();
  return s;
}

}  // namespace driftlab::sim
