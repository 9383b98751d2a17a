// The measurement update shared by the open-loop and closed-loop Kalman filters.
//
// z = H x + v, H = [I_2 0] (the velocity mismatch V_INS - V_GNSS, E and N), v ~ N(0, R):
//   y = z - H x,  S = H P H^T + R,  NIS = y^T S^-1 y  (chi-square with 2 dof when consistent)
//   if NIS <= gate:  K = P H^T S^-1,  x += K y,
//                    P = (I - K H) P (I - K H)^T + K R K^T   (Joseph form)
#pragma once

#include "driftlab/estimators/estimator.h"
#include "driftlab/estimators/gate_lockout.h"
#include "driftlab/ins/error_model.h"

namespace driftlab {

/// Updates x and P in place unless the NIS exceeds gate_chi2 (pass infinity for no gate).
/// The returned sample has t_ns = 0 (the caller stamps it) and used = whether it was applied.
InnovationSample KalmanVelocityUpdate(const Eigen::Vector2d& z, const Eigen::Matrix2d& R,
                                      double gate_chi2, ErrVec* x, ErrMat* P);

/// The same update behind a GateLockout, as both filters run it: a measurement that ends a
/// lock-out is taken ungated after the prior P0 is added back to P (P no longer describes the
/// errors: the re-initialisation of the covariance); the outcome is recorded in *gate. The
/// returned sample is stamped with t_ns.
InnovationSample KalmanVelocityUpdate(const Eigen::Vector2d& z, const Eigen::Matrix2d& R,
                                      TimeNs t_ns, const ErrMat& P0, GateLockout* gate, ErrVec* x,
                                      ErrMat* P);

}  // namespace driftlab
