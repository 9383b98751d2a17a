// The free-inertial job: the mechanization from the initial state with a given gyro correction,
// horizontal channel free, vertical damped from GNSS height; velocity errors INS - GNSS at the
// GNSS times of validity (docs/design.md section 6, steps 2 and 4).
#pragma once

#include <vector>

#include "driftlab/core/flight.h"

namespace driftlab {

struct VelocityErrorSample {
  TimeNs t_ns = 0;
  double dv_e_mps = 0.0;  ///< V_INS - V_GNSS, east
  double dv_n_mps = 0.0;  ///< north
};

struct VelocityErrorStats {
  double rms_e_mps = 0.0, rms_n_mps = 0.0;
  double max_e_mps = 0.0, max_n_mps = 0.0;  ///< max of the absolute value
};

VelocityErrorStats ComputeStats(const std::vector<VelocityErrorSample>& dv);

struct FreeInertialResult {
  std::vector<NavState> nav;  ///< at flight.ins.nav_rate_hz (and the last epoch)
  std::vector<VelocityErrorSample> velocity_error;
  VelocityErrorStats stats;
};

/// Run the free-inertial SINS with the gyros corrected by drift_b (rad/s, subtracted).
/// keep_nav = false skips the trajectory (the comparison only needs the velocity errors).
FreeInertialResult RunFreeInertial(const Flight& flight, const Vec3& drift_b, bool keep_nav = true);

}  // namespace driftlab
