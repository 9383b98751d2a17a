// The two loops of the Kalman drift estimator (method 1) and the per-epoch track they produce.
//
// Open loop (the paper): the mechanization runs free-inertial with raw gyros; the flight is
// linearised along that run (ins/linearized_flight.h) and RunLinearKalman filters (and, with
// smooth, RTS-smooths) the error state. Valid while the free-inertial errors stay small enough
// for the linear model (a few deg/h over tens of minutes; docs/design.md section 4).
//
// Closed loop: the filter drives the mechanization itself. After every epoch the estimate is
// fed back and the error state reset to zero:
//   Strapdown::Correct(Phi, [dVE, dVN, 0])   (computed = (I - [Phi x]) true, dV = V_INS - V_true)
//   drift_total_b += [wx, wy, wz]; SetGyroDrift(drift_total_b)   (measured = true + drift)
//   accel_bias_total_b.xy += [bx, by]; SetAccelBias(accel_bias_total_b)
// so the linearisation stays at the (corrected) truth, as needed for MEMS-class drifts. The RTS
// pass treats the resets as known inputs u_k of the same linear system (estimators/kalman_rts.h):
// the smoothed total drift at epoch k is drift_total_b (before the reset at k) + x_s_k.
//
// GNSS latency: each GNSS velocity is compared with the INS velocity interpolated to its time
// of validity (Flight.gnss[].t_ns = t_log - latency; ins/ins_runner.h). Post-processing at the
// time of validity is equivalent to the real-time scheme that keeps a short INS history and
// compares the late GNSS with the INS of t_log - latency: the linear filter's estimate at the
// validity time, propagated by A over the latency, is the real-time estimate at t_log.
//
// Outages: without GNSS a prediction-only epoch is emitted every max_prediction_gap_s, so the
// covariance grows through the gap and the history shows it.
#pragma once

#include <string>
#include <vector>

#include "driftlab/estimators/estimator.h"
#include "driftlab/estimators/kalman_options.h"

namespace driftlab {

/// One filter run: per epoch the total drift estimate (what the gyros should be corrected by)
/// and its 1-sigma, filtered and (optionally) RTS-smoothed.
struct KalmanTrack {
  std::vector<TimeNs> t_ns;
  std::vector<bool> has_measurement;
  std::vector<Vec3> drift_b, sigma_b;                // filtered, rad/s
  std::vector<Vec3> drift_smooth_b, sigma_smooth_b;  // smoothed (empty without smoothing)
  std::vector<Eigen::Vector2d> sigma_dv_mps;         // filtered 1-sigma of dVE, dVN
  std::vector<Vec3> sigma_phi_rad;                   // filtered 1-sigma of PhiE, PhiN, PhiUP
  std::vector<InnovationSample> innovations;
  long gnss_epochs = 0, updates = 0, rejected = 0;
  long forced_updates = 0;  ///< of the updates, taken ungated after a gate lock-out
  long zupt_updates = 0, zupt_rejected = 0;  ///< zero-velocity updates while stationary
  long vertical_drift_updates = 0;           ///< static drift along the vertical, one per segment
  long withheld_epochs = 0;  ///< closed loop: epochs ending with a correction not yet fed back
  /// feedback: auto, when the run feeding back every correction diverged: what was done then
  /// (this track is the re-run with feedback: determined if that one did not diverge).
  std::string feedback_note;
  /// Final accelerometer bias estimate [bx, by, 0] (m/s^2; NaN without accel_bias_states).
  Vec3 accel_bias_b = Vec3::Constant(kNaN);
  ErrVec x_final;  ///< final error state (open loop: the estimate; closed loop: pre-reset)
  ErrMat P_final;
  double max_abs_mismatch_mps = 0.0;  ///< largest |V_INS - V_GNSS| seen (E or N)
};

KalmanTrack RunKalmanOpenLoop(const Flight& flight, const KalmanOptions& options, bool smooth);
/// The closed loop. With feedback: auto a run that diverges (KalmanDivergence) is followed by
/// one with feedback: determined, which is returned if it does not diverge (feedback_note says
/// so either way).
KalmanTrack RunKalmanClosedLoop(const Flight& flight, const KalmanOptions& options, bool smooth);

/// Why the run diverged, or "" when it did not: its final drift (smoothed when `smooth`) beyond
/// 5 prior sigmas, or most of the GNSS epochs gated. What such a run ends with is no estimate.
std::string KalmanDivergence(const KalmanTrack& track, const KalmanOptions& options, bool smooth);

/// Per axis, the time (s from the first sample) after which |drift(t) - final| <= band for
/// every later sample of the history; 0 if always inside, NaN for an axis without values.
Vec3 SettlingTimeS(const std::vector<DriftHistorySample>& history, const Vec3& final_b,
                   const Vec3& band_b);
/// The same on a history given as times and drifts (a KalmanTrack's t_ns, drift_b: no copy).
Vec3 SettlingTimeS(const std::vector<TimeNs>& t_ns, const std::vector<Vec3>& drift_b,
                   const Vec3& final_b, const Vec3& band_b);

}  // namespace driftlab
