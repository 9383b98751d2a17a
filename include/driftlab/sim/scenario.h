// A simulation scenario: the motion profile, the IMU error model and the GNSS model
// (docs/design.md section 7), as plain data; io/scenario_loader.h reads it from YAML.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "driftlab/core/rotation.h"
#include "driftlab/sim/trajectory.h"

namespace driftlab::sim {

struct ImuErrorModel {
  double rate_hz = 100.0;
  Vec3 gyro_drift_deg_per_h = Vec3::Zero();      ///< constant, body RFU
  double arw_deg_per_sqrt_h = 0.0;               ///< gyro white noise
  double gyro_bias_instability_deg_per_h = 0.0;  ///< first-order Gauss-Markov sigma
  double gyro_bias_tau_s = 600.0;                ///< and its correlation time
  Vec3 gyro_scale_factor_ppm = Vec3::Zero();
  Vec3 accel_bias_mps2 = Vec3::Zero();
  double vrw_mps_per_sqrt_h = 0.0;  ///< accelerometer white noise
  Vec3 accel_scale_factor_ppm = Vec3::Zero();
};

struct Outage {
  double start_s = 0.0;
  double duration_s = 0.0;
};

struct GnssModel {
  double rate_hz = 10.0;
  double sigma_v_mps = 0.05;
  double sigma_pos_m = 1.0;
  double latency_s = 0.0;  ///< logged time = time of validity + latency
  std::vector<Outage> outages;
  double outlier_fraction = 0.0;  ///< share of epochs with a velocity outlier
  double outlier_mps = 5.0;       ///< outlier size (random horizontal direction)
  /// The antenna's position from the IMU in body RFU, m: the receiver measures the antenna's
  /// velocity v + C_n_b (w_nb_b x l) and position.
  Vec3 lever_arm_b_m = Vec3::Zero();
};

struct Scenario {
  std::string name = "scenario";
  std::uint64_t seed = 1;
  MotionProfile profile;
  ImuErrorModel imu;
  GnssModel gnss;
  double truth_rate_hz = 10.0;
  std::string source_path;
};

}  // namespace driftlab::sim
