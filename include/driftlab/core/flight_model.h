// The flight model: what every method must assume alike about one flight, declared once
// (issue 12). The sensor's noise and bias priors come from `imu.grade` (a preset of the sensor
// class) or `imu.*` keys; the initial-state uncertainty from `initial.*_sigma_*` (a property of
// how the initial state was obtained, not of a method); the antenna lever arm from
// `gnss.lever_arm_b_m`. Each method starts from these values and its own YAML section may
// override them (method section > imu:/initial: keys > grade preset > built-in default);
// `summary.json` lists every effective value with its source.
#pragma once

#include <string>
#include <vector>

#include "driftlab/core/rotation.h"

namespace driftlab {

/// Noise and bias priors of one sensor class. The numbers are typical datasheet values of the
/// class; docs/flight_model.md gives the parts they come from.
struct ImuGradePreset {
  const char* name;
  double arw_deg_per_sqrt_h;     ///< gyro angle random walk
  double vrw_mps_per_sqrt_h;     ///< accelerometer velocity random walk
  double drift_sigma_deg_per_h;  ///< 1-sigma of the constant gyro drift (turn-on bias)
  double accel_bias_sigma_mps2;  ///< 1-sigma of the accelerometer bias
};

/// navigation, tactical, industrial, mems (in that order); nullptr for an unknown name.
const ImuGradePreset* FindImuGrade(const std::string& name);
const std::vector<ImuGradePreset>& ImuGrades();

/// One effective value of the model or of a method's options, for summary.json.
struct ModelEntry {
  std::string key;     ///< e.g. "imu.arw_deg_per_sqrt_h", "kalman.heading_sigma_deg"
  double value = 0.0;  ///< in the unit the key names
  std::string source;  ///< grade | imu | initial | gnss | kalman | smoother | ... | default
};

/// The grade a flight that declares no sensor is assumed to have (with a note saying so).
inline constexpr const char* kDefaultImuGrade = "tactical";

struct FlightModel {
  std::string grade = kDefaultImuGrade;  ///< the preset the noise priors start from
  // The tactical preset (ImuGrades()); the loader sets the flight's own.
  double arw_deg_per_sqrt_h = 0.15;
  double vrw_mps_per_sqrt_h = 0.06;
  double drift_sigma_deg_per_h = 10.0;
  double accel_bias_sigma_mps2 = 0.01;

  double attitude_sigma_deg = 0.1;  ///< initial tilt (PhiE, PhiN), 1-sigma
  double heading_sigma_deg = 0.5;   ///< initial heading (PhiUP), 1-sigma
  double velocity_sigma_mps = 0.1;  ///< initial horizontal velocity, 1-sigma
  double position_sigma_m = 5.0;    ///< initial horizontal position, 1-sigma

  /// GNSS antenna position from the IMU in body RFU axes, m: the velocity mismatch uses the
  /// antenna velocity v_n + C_n_b (w_nb_b x lever_arm_b_m).
  Vec3 lever_arm_b_m = Vec3::Zero();
  /// Sensor-to-body rotation applied after the `imu.axes` preset (roll, pitch, yaw in deg).
  Vec3 mounting_deg = Vec3::Zero();

  /// Every effective value and where it came from.
  std::vector<ModelEntry> entries;
  /// What was assumed because the flight did not say (also printed on stderr).
  std::vector<std::string> notes;

  /// The value of an entry's source, or "" when the key has no entry.
  std::string SourceOf(const std::string& key) const;
};

}  // namespace driftlab
