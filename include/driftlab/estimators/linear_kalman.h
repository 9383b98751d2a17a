// Kalman filter and Rauch-Tung-Striebel backward pass over a LinearizedFlight (the open-loop
// linear problem). The Kalman estimator (method 1) uses it in its open-loop mode, and the batch
// smoother is cross-checked against its RTS output on the same A_k, Qd_k, R_k.
#pragma once

#include <limits>
#include <vector>

#include "driftlab/estimators/estimator.h"
#include "driftlab/estimators/kalman_rts.h"
#include "driftlab/ins/linearized_flight.h"

namespace driftlab {

struct LinearKalmanOptions {
  /// Chi-square gate on the 2-dof NIS; infinity disables gating.
  double gate_chi2 = std::numeric_limits<double>::infinity();
  /// After this long of consecutive rejections the next measurement is taken ungated
  /// (estimators/gate_lockout.h); 0 = never.
  double max_gate_lockout_s = 0.0;
  bool smooth = true;  ///< run the RTS backward pass
  /// With smooth: keep every smoothed state in the result (x_smooth, P_smooth), or (false)
  /// keep none and hand each to on_smoothed only: 904 bytes less per epoch, for callers that
  /// need a few components (the open-loop Kalman estimator keeps the drifts and their sigmas).
  bool keep_smoothed = true;
  /// With smooth, called once per epoch, last epoch first (estimators/kalman_rts.h).
  RtsEpochFn on_smoothed;
};

struct LinearKalmanResult {
  // One entry per epoch of the LinearizedFlight (after its update, if any).
  std::vector<ErrVec> x_filt, x_smooth;  ///< x_smooth: empty unless smooth and keep_smoothed
  std::vector<ErrMat> P_filt, P_smooth;
  std::vector<InnovationSample> innovations;  ///< one per measurement epoch
  long updates = 0, rejected = 0;
  long forced_updates = 0;  ///< taken ungated after a gate lock-out
};

/// x0, P0: the prior at lin.t0_ns.
LinearKalmanResult RunLinearKalman(const LinearizedFlight& lin, const ErrVec& x0, const ErrMat& P0,
                                   const LinearKalmanOptions& options);

}  // namespace driftlab
