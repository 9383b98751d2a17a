// Plain linear Kalman filter (Joseph-form update, chi-square gate on the NIS with a lock-out limit)
// and RTS pass over a LinearizedFlight. No tuning happens here: the model, noise and prior are all
// inputs.
#include "driftlab/estimators/linear_kalman.h"

#include "driftlab/estimators/kalman_rts.h"
#include "driftlab/estimators/kalman_update.h"

namespace driftlab {

LinearKalmanResult RunLinearKalman(const LinearizedFlight& lin, const ErrVec& x0, const ErrMat& P0,
                                   const LinearKalmanOptions& options) {
  const size_t N = lin.epochs.size();

  LinearKalmanResult r;
  r.x_filt.reserve(N);
  r.P_filt.reserve(N);
  std::vector<ErrVec> x_pred;
  if (options.smooth) x_pred.reserve(N);

  ErrVec x = x0;
  ErrMat P = P0;
  GateLockout gate(options.gate_chi2, options.max_gate_lockout_s);
  ErrMat A, Qd;
  for (size_t k = 0; k < N; ++k) {
    const LinearizedEpoch& e = lin.epochs[k];
    // Prediction: x = A x, P = A P A^T + Qd.
    lin.Transition(k, &A, &Qd);
    x = A * x;
    P = A * P * A.transpose() + Qd;
    P = 0.5 * (P + P.transpose());
    if (options.smooth) x_pred.push_back(x);

    if (e.has_measurement) {
      const InnovationSample in = KalmanVelocityUpdate(e.z, e.R, e.t_ns, P0, &gate, &x, &P);
      if (in.used) {
        ++r.updates;
      } else {
        ++r.rejected;
      }
      r.innovations.push_back(in);
    }
    r.x_filt.push_back(x);
    r.P_filt.push_back(P);
  }

  r.forced_updates = gate.forced_updates();

  if (options.smooth && N > 0) {
    if (options.keep_smoothed) {
      RtsBackwardPass(lin, r.x_filt, r.P_filt, x_pred, &r.x_smooth, &r.P_smooth);
      if (options.on_smoothed)
        for (size_t k = N; k-- > 0;) options.on_smoothed(k, r.x_smooth[k], r.P_smooth[k]);
    } else if (options.on_smoothed) {
      RtsBackwardPass(lin, r.x_filt, r.P_filt, x_pred, options.on_smoothed);
    }
  }
  return r;
}

}  // namespace driftlab
