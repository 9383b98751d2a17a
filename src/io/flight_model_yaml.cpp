#include "driftlab/io/flight_model_yaml.h"

#include <cstdio>
#include <string>

#include "driftlab/core/units.h"

namespace driftlab::io {
namespace {

std::string Fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

FlightModel LoadFlightModel(YamlMap& imu, YamlMap& init, YamlMap& gnss) {
  FlightModel m;
  std::vector<std::string> names;
  for (const ImuGradePreset& g : ImuGrades()) names.push_back(g.name);
  const bool has_grade = imu.GetEnum("grade", names, &m.grade);
  const ImuGradePreset* g = FindImuGrade(m.grade);
  if (!g) g = FindImuGrade(kDefaultImuGrade);
  // Grade preset first, then the imu: keys that override it.
  struct Noise {
    const char* key;
    double* field;
    double preset;
    Range range;
  };
  const Noise noise[] = {
      {"arw_deg_per_sqrt_h", &m.arw_deg_per_sqrt_h, g->arw_deg_per_sqrt_h, Range::Positive(100.0)},
      {"vrw_mps_per_sqrt_h", &m.vrw_mps_per_sqrt_h, g->vrw_mps_per_sqrt_h, Range::Positive(100.0)},
      {"drift_sigma_deg_per_h", &m.drift_sigma_deg_per_h, g->drift_sigma_deg_per_h,
       Range::Positive(units::kMaxDriftDegPerH)},
      {"accel_bias_sigma_mps2", &m.accel_bias_sigma_mps2, g->accel_bias_sigma_mps2,
       Range::Positive(10.0)},
  };
  bool any_noise = false;
  for (const Noise& n : noise) {
    *n.field = n.preset;
    const bool given = imu.Get(n.key, n.field, n.range);
    any_noise = any_noise || given;
    m.entries.push_back(
        {std::string("imu.") + n.key, *n.field, given ? "imu" : (has_grade ? "grade" : "default")});
  }
  if (!has_grade && !any_noise) {
    m.notes.push_back(std::string("imu: no grade and no noise given: assumed imu.grade: ") +
                      kDefaultImuGrade + " (ARW " + Fmt(m.arw_deg_per_sqrt_h) +
                      " deg/sqrt(h), VRW " + Fmt(m.vrw_mps_per_sqrt_h) + " m/s/sqrt(h), drift " +
                      "sigma " + Fmt(m.drift_sigma_deg_per_h) + " deg/h, accelerometer-bias " +
                      "sigma " + Fmt(m.accel_bias_sigma_mps2) +
                      " m/s^2); set imu.grade (navigation|tactical|industrial|mems) or "
                      "imu.arw_deg_per_sqrt_h, imu.vrw_mps_per_sqrt_h, imu.drift_sigma_deg_per_h, "
                      "imu.accel_bias_sigma_mps2 to describe your sensor");
  }
  if (imu.Get("mounting_deg", &m.mounting_deg, Range::Symmetric(360.0)))
    m.entries.push_back({"imu.mounting_deg", 0.0, "imu"});

  struct Initial {
    const char* key;
    double* field;
    Range range;
  };
  const Initial initial[] = {
      {"attitude_sigma_deg", &m.attitude_sigma_deg, Range::Positive(90.0)},
      {"heading_sigma_deg", &m.heading_sigma_deg, Range::Positive(180.0)},
      {"velocity_sigma_mps", &m.velocity_sigma_mps, Range::Positive(1000.0)},
      {"position_sigma_m", &m.position_sigma_m, Range::Positive(1.0e6)},
  };
  bool any_initial = false;
  for (const Initial& i : initial) {
    const bool given = init.Get(i.key, i.field, i.range);
    any_initial = any_initial || given;
    m.entries.push_back({std::string("initial.") + i.key, *i.field, given ? "initial" : "default"});
  }
  if (!any_initial) {
    m.notes.push_back("initial: no uncertainty given: assumed tilt " + Fmt(m.attitude_sigma_deg) +
                      " deg, heading " + Fmt(m.heading_sigma_deg) + " deg, velocity " +
                      Fmt(m.velocity_sigma_mps) + " m/s, position " + Fmt(m.position_sigma_m) +
                      " m (1 sigma); set initial.attitude_sigma_deg, heading_sigma_deg, "
                      "velocity_sigma_mps, position_sigma_m to how the initial state was "
                      "obtained");
  }
  const bool arm = gnss.Get("lever_arm_b_m", &m.lever_arm_b_m, Range::Symmetric(100.0));
  for (int k = 0; k < 3; ++k)
    m.entries.push_back({std::string("gnss.lever_arm_b_m[") + char('0' + k) + "]",
                         m.lever_arm_b_m(k), arm ? "gnss" : "default"});
  return m;
}

}  // namespace driftlab::io
