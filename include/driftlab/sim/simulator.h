// The simulator: trajectory + IMU error model + GNSS model -> the same files a real flight has,
// plus the truth (`driftlab simulate`).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "driftlab/core/flight.h"
#include "driftlab/sim/scenario.h"

namespace driftlab::sim {

struct SimOutput {
  std::string name;
  NavState initial;              ///< exact truth at t = 0
  std::vector<ImuSample> imu;    ///< with sensor errors; interval (t_{k-1}, t_k]
  std::vector<GnssSample> gnss;  ///< t_ns = validity, t_log_ns = validity + latency
  std::vector<NavState> truth;   ///< at the truth rate (or every IMU epoch, see options)
  Vec3 drift_b = Vec3::Zero();   ///< constant gyro drift, rad/s
  double gnss_latency_s = 0.0;
  double gnss_sigma_v_mps = 0.05;
  /// The sensor's true white noise (the flight model a simulated flight declares; 0 = none).
  double arw_deg_per_sqrt_h = 0.0;
  double vrw_mps_per_sqrt_h = 0.0;
  Vec3 lever_arm_b_m = Vec3::Zero();  ///< of the GNSS antenna (declared in flight.yaml)
};

struct SimulateOptions {
  std::uint64_t seed = 1;
  bool truth_at_imu_rate = false;  ///< tests: keep every IMU epoch of the truth
  bool perfect_sensors = false;    ///< ignore the IMU error model entirely
};

SimOutput Simulate(const Scenario& scenario, const SimulateOptions& options);

/// A Flight in memory (as LoadFlight would give from the written files, latency included): its
/// flight model declares the true ARW and VRW where they are > 0, the rest is the default.
Flight ToFlight(const SimOutput& sim);

}  // namespace driftlab::sim
