// Shared helpers for the tests: paths, scenarios, error metrics.
#pragma once

#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "driftlab/core/earth.h"
#include "driftlab/core/flight.h"
#include "driftlab/core/nav_state.h"
#include "driftlab/estimators/compensation_options.h"
#include "driftlab/estimators/kalman_options.h"
#include "driftlab/estimators/smoother_options.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/method_options.h"
#include "driftlab/io/scenario_loader.h"
#include "driftlab/io/strict_yaml.h"
#include "driftlab/sim/scenario.h"

namespace driftlab::test {

/// A flight with the options a test gives each method (what the flight file's method sections
/// would say); the options start at the structs' defaults.
struct OptFlight : Flight {
  OptFlight() = default;
  OptFlight(const Flight& f) : Flight(f) {}  // NOLINT: implicit on purpose
  KalmanOptions kalman;
  CompensationOptions compensation;
  SmootherOptions smoother;
};

/// A loaded flight file as an OptFlight: the flight and its sections' options.
inline OptFlight FromSetup(const io::FlightSetup& setup) {
  OptFlight f(setup.flight);
  f.kalman = setup.kalman;
  f.compensation = setup.compensation;
  f.smoother = setup.smoother;
  return f;
}

inline std::string SourcePath(const std::string& rel) {
  return std::string(DRIFTLAB_SOURCE_DIR) + "/" + rel;
}

inline std::string ReadFileText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline sim::Scenario HeliScenario() {
  return io::LoadScenario(SourcePath("configs/scenarios/heli_moscow_60min.yaml"));
}

/// Horizontal position error in metres.
inline double HorizontalErrorM(const NavState& a, const NavState& b) {
  return earth::EnOffsetM(b.lat_rad, b.lon_rad, a.lat_rad, a.lon_rad).norm();
}

/// Attitude error angle in radians.
inline double AttitudeErrorRad(const NavState& a, const NavState& b) {
  return LogSO3(a.C_n_b().transpose() * b.C_n_b()).norm();
}

/// The largest horizontal position (m) and attitude (rad) errors of `nav` against the truth
/// samples at the same times.
struct NavErrors {
  double max_pos_m = 0.0, max_att_rad = 0.0;
};
inline NavErrors MaxNavErrors(const std::vector<NavState>& nav,
                              const std::vector<NavState>& truth) {
  NavErrors e;
  size_t j = 0;
  for (const NavState& n : nav) {
    while (j < truth.size() && truth[j].t_ns < n.t_ns) ++j;
    if (j == truth.size() || truth[j].t_ns != n.t_ns) continue;
    e.max_pos_m = std::max(e.max_pos_m, HorizontalErrorM(n, truth[j]));
    e.max_att_rad = std::max(e.max_att_rad, AttitudeErrorRad(n, truth[j]));
  }
  return e;
}

/// 20 minutes of the helicopter flight (three turns and the climb), 50 Hz IMU.
inline sim::Scenario TwentyMinuteHeli(double gnss_rate_hz) {
  sim::Scenario sc = HeliScenario();
  sc.profile.segments.resize(6);
  sim::Segment tail;
  tail.duration_s = 1200.0 - sc.profile.DurationS();
  sc.profile.segments.push_back(tail);
  sc.imu.rate_hz = 50;
  sc.gnss.rate_hz = gnss_rate_hz;
  return sc;
}

/// An estimator's options read from the YAML text of its section, as the flight loader reads
/// them; throws InputError with every bad key ("test.yaml:line: section.key: ...").
template <class Options>
Options LoadOptionsSection(const std::string& yaml, const char* section,
                           void (*load)(io::YamlMap&, Options*)) {
  auto errors = std::make_shared<io::YamlErrors>("test.yaml");
  io::YamlMap m(YAML::Load(yaml), section, errors);
  Options o;
  load(m, &o);
  errors->ThrowIfAny();
  return o;
}

/// Smoother options whose process noise is the scenario's own IMU noise (ARW, VRW).
/// A MEMS-class flight (issue 12): drifts 40 / -25 / 15 deg/h, VRW 0.3 m/s/sqrt(h), 50 Hz IMU,
/// 5 Hz GNSS at 0.1 m/s, 30 m/s with 15 deg/s turns (180 and -270 deg) every 40 s.
inline sim::Scenario MemsScenario(double duration_s, double arw_deg_per_sqrt_h) {
  sim::Scenario sc = HeliScenario();
  sc.imu.rate_hz = 50.0;
  sc.imu.gyro_drift_deg_per_h = Vec3(40.0, -25.0, 15.0);
  sc.imu.arw_deg_per_sqrt_h = arw_deg_per_sqrt_h;
  sc.imu.vrw_mps_per_sqrt_h = 0.3;
  sc.gnss.rate_hz = 5.0;
  sc.gnss.sigma_v_mps = 0.1;
  sc.profile.speed_mps = 30.0;
  sc.profile.segments.clear();
  auto seg = [](sim::Segment::Type t, double a, double b) {
    sim::Segment s;
    s.type = t;
    if (t == sim::Segment::Type::kStraight) s.duration_s = a;
    if (t == sim::Segment::Type::kTurn) s.angle_deg = a, s.rate_deg_s = b;
    return s;
  };
  using T = sim::Segment::Type;
  while (sc.profile.DurationS() < duration_s - 130.0) {
    for (const sim::Segment& s : {seg(T::kStraight, 40, 0), seg(T::kTurn, 180, 15),
                                  seg(T::kStraight, 40, 0), seg(T::kTurn, -270, 15)})
      sc.profile.segments.push_back(s);
  }
  sc.profile.segments.push_back(seg(T::kStraight, duration_s - sc.profile.DurationS(), 0));
  return sc;
}

inline SmootherOptions SmootherNoiseOf(const sim::Scenario& sc) {
  SmootherOptions o;
  o.arw_deg_per_sqrt_h = sc.imu.arw_deg_per_sqrt_h;
  o.vrw_mps_per_sqrt_h = sc.imu.vrw_mps_per_sqrt_h;
  return o;
}

/// A straight-and-level (or stationary) profile of the given duration.
inline sim::MotionProfile StraightProfile(double duration_s, double speed_mps,
                                          double lat_deg = 55.75) {
  sim::MotionProfile p;
  p.lat_deg = lat_deg;
  p.lon_deg = 37.62;
  p.h_m = 600.0;
  p.speed_mps = speed_mps;
  sim::Segment s;
  s.type = sim::Segment::Type::kStraight;
  s.duration_s = duration_s;
  p.segments = {s};
  return p;
}

/// At rest for rest_s, accelerate to 30 m/s, fly turns and straight legs for 12 minutes, slow
/// down to a stop and rest rest_s more: a MEMS-class unit (VRW 0.3 m/s/sqrt(h)), 5 Hz GNSS.
inline sim::Scenario GroundAndFlightScenario(double rest_s, const Vec3& drift_deg_per_h,
                                             double arw_deg_per_sqrt_h) {
  sim::Scenario sc;
  sc.imu.rate_hz = 50.0;
  sc.imu.gyro_drift_deg_per_h = drift_deg_per_h;
  sc.imu.arw_deg_per_sqrt_h = arw_deg_per_sqrt_h;
  sc.imu.vrw_mps_per_sqrt_h = 0.3;
  sc.gnss.rate_hz = 5.0;
  sc.gnss.sigma_v_mps = 0.1;
  sc.profile = StraightProfile(rest_s, 0.0);
  sc.profile.heading_deg = 30.0;
  using T = sim::Segment::Type;
  auto seg = [](T t, double a, double b) {
    sim::Segment s;
    s.type = t;
    if (t == T::kStraight) s.duration_s = a;
    if (t == T::kTurn) s.angle_deg = a, s.rate_deg_s = b;
    if (t == T::kSpeed) s.to_mps = a, s.accel_mps2 = b;
    return s;
  };
  sc.profile.segments.push_back(seg(T::kSpeed, 30.0, 1.5));
  for (int i = 0; i < 3; ++i)
    for (const sim::Segment& s : {seg(T::kStraight, 60, 0), seg(T::kTurn, 180, 6),
                                  seg(T::kStraight, 60, 0), seg(T::kTurn, -270, 6)})
      sc.profile.segments.push_back(s);
  sc.profile.segments.push_back(seg(T::kSpeed, 0.0, 1.5));
  sc.profile.segments.push_back(seg(T::kStraight, rest_s, 0));
  return sc;
}

}  // namespace driftlab::test
