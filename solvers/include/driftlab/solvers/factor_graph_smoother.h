// Method 3 as a nonlinear factor graph (`smoother.formulation: factor_graph`,
// docs/math/factor_graph.md): a navigation state per node (attitude on the quaternion manifold,
// velocity, position), nodes at the GNSS epochs (or every smoother.node_interval_s, and through
// GNSS gaps every max_prediction_gap_s), an IMU preintegration factor between consecutive nodes
// (imu_preintegration.h, nav_factors.h), one constant bias block [drift_b; accel_bias_b], GNSS
// velocity factors at their time of validity (lever arm, robust loss), GNSS height (or, with
// smoother.use_gnss_position, position) factors, and a prior on the first node from the flight
// model. Solved by Levenberg-Marquardt in Ceres (SPARSE_NORMAL_CHOLESKY on SuiteSparse), started
// from a mechanization corrected by the closed-loop Kalman filter's drift with its velocity and
// position reset to GNSS at every epoch, so it starts close whatever the flight's length.
//
// The bias enters the preintegration to first order; the preintegration is redone at the new
// bias (and the navigation-frame rates at the new states) only when the bias has moved by more
// than the first-order model allows (|d drift| x longest interval > 1e-5 rad): an outer pass.
#pragma once

#include "driftlab/core/flight.h"
#include "driftlab/estimators/smoother_options.h"
#include "driftlab/solvers/smoother_estimator.h"

namespace driftlab::solvers {

/// Run the factor-graph smoother. Throws InputError for invalid options; never prints.
SmootherRun RunFactorGraphSmoother(const Flight& flight, const SmootherOptions& options);

}  // namespace driftlab::solvers
