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

/// A reference series logged by the vehicle itself (e.g. the onboard EKF's gyro bias):
/// not truth, shown beside the estimates.
struct OnboardGyroBias {
  std::vector<TimeNs> t_ns;
  std::vector<Vec3> bias_b;  ///< rad/s, body RFU, the value to subtract from the gyros
  std::string label;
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
  InsOptions ins;
  FlightModel model;
  std::optional<OnboardGyroBias> onboard_gyro_bias;
  /// What the loader changed or doubted (e.g. a flight split at an IMU gap), for the user.
  std::vector<std::string> warnings;

  double DurationS() const { return imu.empty() ? 0.0 : DtSeconds(initial.t_ns, imu.back().t_ns); }
};

}  // namespace driftlab
