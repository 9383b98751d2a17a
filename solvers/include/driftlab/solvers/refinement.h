// The post-mission refinement product of the smoother (`driftlab refine`): the IMU log with the
// estimated gyro drifts (and accelerometer biases) removed, and the smoothed trajectory.
#pragma once

#include <vector>

#include "driftlab/core/flight.h"
#include "driftlab/solvers/smoother_estimator.h"

namespace driftlab::solvers {

/// Canonical increments with the corrections removed, dtheta_b -= drift_b dt and
/// dvel_b -= accel_bias_b dt, preceded by a row at the initial time that opens the first interval
/// (as io::WriteImuIncrements expects). Running the mechanization on it without corrections
/// equals running it on the raw log with SetGyroDrift(drift_b), SetAccelBias(accel_bias_b).
std::vector<ImuSample> CorrectedImu(const Flight& flight, const Vec3& drift_b,
                                    const Vec3& accel_bias_b);

/// The smoothed trajectory at flight.ins.nav_rate_hz: the mechanization of the smoother's last
/// linearisation (its gyro/accelerometer correction and corrected initial state) with the
/// smoothed errors of that solve removed, interpolated linearly between epochs:
///   C_n_b <- Exp(Phi) C_n_b,   v_EN <- v_EN - dV,   (lat, lon) <- (lat, lon) - int dV dt
/// (the error states hold no position: the position error is the integral of the velocity
/// error from the initial position, taken as exact).
/// With the factor graph (run.nodes set): the mechanization with the final corrections from the
/// first node, moved onto each smoothed node state as it passes the node's time.
std::vector<NavState> RefinedTrajectory(const Flight& flight, const SmootherRun& run);

}  // namespace driftlab::solvers
