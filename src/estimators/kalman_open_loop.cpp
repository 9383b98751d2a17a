// Open loop: linearise along the free-inertial run with raw gyros and filter the error state.
#include <cmath>

#include "driftlab/estimators/kalman_track.h"
#include "driftlab/estimators/linear_kalman.h"

namespace driftlab {

KalmanTrack RunKalmanOpenLoop(const Flight& flight, const KalmanOptions& o, bool smooth) {
  LinearizeOptions lo;
  lo.model = o.ErrorModel();
  lo.propagation_interval_s = o.propagation_interval_s;
  lo.max_prediction_gap_s = o.max_prediction_gap_s;
  lo.initial = flight.initial;
  LinearizedFlight lin = Linearize(flight, lo);
  if (o.gnss_sigma_v_mps > 0.0) {
    for (LinearizedEpoch& e : lin.epochs)
      e.R = Eigen::Matrix2d::Identity() * o.gnss_sigma_v_mps * o.gnss_sigma_v_mps;
  }

  const int n = lin.num_states();
  LinearKalmanOptions ko;
  ko.gate_chi2 = o.GateChi2();
  ko.max_gate_lockout_s = o.max_gate_lockout_s;
  ko.smooth = smooth;
  KalmanTrack tr;
  const size_t N = lin.epochs.size();
  // Of the smoothed states only the drifts and their sigmas are kept.
  ko.keep_smoothed = false;
  if (smooth) {
    tr.drift_smooth_b.resize(N);
    tr.sigma_smooth_b.resize(N);
    ko.on_smoothed = [&tr](size_t k, const ErrVec& x_s, const ErrMat& P_s) {
      tr.drift_smooth_b[k] = x_s.segment<3>(kDriftX);
      tr.sigma_smooth_b[k] = P_s.diagonal().segment<3>(kDriftX).cwiseSqrt();
    };
  }
  const LinearKalmanResult r = RunLinearKalman(lin, ErrVec::Zero(n), o.InitialCovariance(), ko);

  tr.t_ns.reserve(N);
  tr.has_measurement.reserve(N);
  tr.drift_b.reserve(N);
  tr.sigma_b.reserve(N);
  tr.sigma_dv_mps.reserve(N);
  tr.sigma_phi_rad.reserve(N);
  for (size_t k = 0; k < N; ++k) {
    const LinearizedEpoch& e = lin.epochs[k];
    tr.t_ns.push_back(e.t_ns);
    tr.has_measurement.push_back(e.has_measurement);
    if (e.has_measurement) {
      ++tr.gnss_epochs;
      tr.max_abs_mismatch_mps = std::max(tr.max_abs_mismatch_mps, e.z.cwiseAbs().maxCoeff());
    }
    tr.drift_b.push_back(r.x_filt[k].segment<3>(kDriftX));
    tr.sigma_b.push_back(r.P_filt[k].diagonal().segment<3>(kDriftX).cwiseSqrt());
    tr.sigma_dv_mps.push_back(r.P_filt[k].diagonal().segment<2>(kDVE).cwiseSqrt());
    tr.sigma_phi_rad.push_back(r.P_filt[k].diagonal().segment<3>(kPhiE).cwiseSqrt());
  }
  tr.innovations = r.innovations;
  tr.updates = r.updates;
  tr.rejected = r.rejected;
  tr.forced_updates = r.forced_updates;
  if (N > 0) {
    tr.x_final = r.x_filt.back();
    tr.P_final = r.P_filt.back();
    if (n == kMaxStates)
      tr.accel_bias_b = Vec3(tr.x_final(kAccelBiasX), tr.x_final(kAccelBiasY), 0.0);
  } else {
    tr.x_final = ErrVec::Zero(n);
    tr.P_final = o.InitialCovariance();
  }
  return tr;
}

}  // namespace driftlab
