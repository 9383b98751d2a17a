// One flight as every method sees it, as plain data: IMU increments in body RFU, GNSS at its
// time of validity, optional truth, the initial state and the flight model (the sensor's noise
// and bias priors, how well the initial state is known, the antenna lever arm), declared once
// for every method. No YAML and no method options here: io/ reads them, and each estimator is
// handed its own options (docs/conventions.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "driftlab/core/flight_model.h"
#include "driftlab/core/nav_state.h"

namespace driftlab {

struct GnssSample {
  TimeNs t_ns = 0;      ///< time of validity = logging time - latency
  TimeNs t_log_ns = 0;  ///< logging time as in the file
  double lat_rad = 0.0, lon_rad = 0.0, h_m = 0.0;
  Vec3 v_n = Vec3::Zero();  ///< ENU, m/s
  double sigma_v_mps = 0.05;
  double sigma_pos_m = 1.0;
};

enum class VerticalMode { kFree, kDamped };

/// How the free-inertial runs treat the vertical channel and what they write.
struct InsOptions {
  VerticalMode vertical = VerticalMode::kDamped;
  double vertical_time_constant_s = 10.0;
  double nav_rate_hz = 10.0;  ///< rate of nav.csv rows
  bool Validate(std::string* why) const;
};

/// How stationary segments (the vehicle at rest on the ground) are told apart, YAML section
/// `stationary:`, and what the methods do with them. A window is stationary when every GNSS
/// speed in it is below gnss_speed_max_mps (and GNSS is there) and the standard deviations of
/// the gyros and accelerometers over it are below the limits; a segment is a run of stationary
/// windows at least min_duration_s long, less margin_s at each end.
struct StationaryOptions {
  bool detect = true;                   ///< false: no segment (no static method, no ZUPT)
  double window_s = 1.0;                ///< length of the windows the statistics are taken over
  double gnss_speed_max_mps = 0.5;      ///< GNSS horizontal speed limit
  double gyro_std_max_deg_per_s = 3.0;  ///< per axis (a taxiing aircraft: 6-30 deg/s)
  double accel_std_max_mps2 = 0.3;      ///< per axis (engine vibration on the ground: 0.02-0.1)
  double min_duration_s = 10.0;
  double margin_s = 1.0;
  bool zupt = true;  ///< zero-velocity updates in the Kalman filter and the factor graph
  double zupt_sigma_mps = 0.05;  ///< 1-sigma of a zero-velocity update (per axis)
  double zupt_interval_s = 1.0;  ///< one update this often while stationary
  bool Validate(std::string* why) const;
};

/// One stationary segment.
struct StationarySegment {
  TimeNs from_ns = 0, to_ns = 0;
  double DurationS() const { return DtSeconds(from_ns, to_ns); }
};

/// A reference series logged by the vehicle itself (e.g. the onboard EKF's gyro bias):
/// not truth, shown beside the estimates.
struct OnboardGyroBias {
  std::vector<TimeNs> t_ns;
  std::vector<Vec3> bias_b;  ///< rad/s, body RFU, the value to subtract from the gyros
  std::string label;
  /// The IMU was read as logged, with these biases already subtracted (umn_thor with
  /// imu.restore_raw: false): applying them again would count them twice.
  bool already_subtracted = false;
};

struct Flight {
  std::string name;
  std::string config_path;
  /// Every file the flight was read from (the YAML, IMU, GNSS, truth, onboard log): a run
  /// refuses an output folder that holds one of them.
  std::vector<std::string> input_files;
  std::vector<ImuSample> imu;         ///< strictly after initial.t_ns, strictly increasing
  std::vector<GnssSample> gnss;       ///< sorted by time of validity, inside the IMU span
  std::vector<NavState> truth;        ///< optional
  std::optional<Vec3> truth_drift_b;  ///< rad/s
  NavState initial;
  double gnss_latency_s = 0.0;
  double gnss_latency_sigma_s = 0.0;             ///< of an estimated latency (0: declared)
  std::string gnss_latency_source = "declared";  ///< declared | auto | auto (not determined...)
  InsOptions ins;
  StationaryOptions stationary;
  FlightModel model;
  std::optional<OnboardGyroBias> onboard_gyro_bias;
  /// What the loader changed or doubted (e.g. a flight split at an IMU gap), for the user.
  std::vector<std::string> warnings;

  double DurationS() const { return imu.empty() ? 0.0 : DtSeconds(initial.t_ns, imu.back().t_ns); }
};

}  // namespace driftlab
