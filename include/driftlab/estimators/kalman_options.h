// Options of the Kalman filter drift estimator (method 1), YAML section `kalman:`.
//
// Human units in the YAML and in the field names; KalmanOptions::ErrorModel() and
// InitialCovariance() convert to SI once. Defaults are for the helicopter-class unit of the
// paper (drifts of a few deg/h, ARW 0.005 deg/sqrt(h), VRW 0.01 m/s/sqrt(h)).
//
//   kalman:
//     mode: closed_loop            # open_loop (the paper: filter along the free-inertial run)
//     model: full                  # full | paper (eq. 1)
//     projection: full             # full | heading_only (the paper's scalar formulas)
//     accel_bias_states: true      # horizontal accelerometer biases [bx, by] (false: the
//                                  # paper's 8-state model)
//     propagation_interval_s: 0.1  # longest step of one discretisation of the error model
//     max_prediction_gap_s: 1.0    # without GNSS, a prediction-only epoch this often
//     gate_chi2: 13.8              # chi-square gate on the 2-dof NIS (0: no gating)
//     max_gate_lockout_s: 5.0      # after this long of consecutive rejections, take the next
//                                  # measurement ungated (0: never; estimators/gate_lockout.h)
//     history_interval_s: 1.0      # spacing of the drift history (0: every epoch)
//     drift_sigma_deg_per_h: 5.0   # initial 1-sigma of each gyro drift
//     attitude_sigma_deg: 0.1      # initial 1-sigma of PhiE, PhiN (tilt)
//     heading_sigma_deg: 0.5       # initial 1-sigma of PhiUP
//     velocity_sigma_mps: 0.1      # initial 1-sigma of dVE, dVN
//     accel_bias_sigma_mps2: 0.01  # initial 1-sigma of bx, by
//     arw_deg_per_sqrt_h: 0.005    # gyro angle random walk (process noise on Phi)
//     vrw_mps_per_sqrt_h: 0.01     # accelerometer velocity random walk (process noise on dV)
//     drift_rw_deg_per_h_per_sqrt_h: 0.0       # optional random walk of the drifts
//     accel_bias_rw_mps2_per_sqrt_h: 0.0       # optional random walk of the accel biases
//     gnss_sigma_v_mps: 0.0        # > 0: overrides the GNSS velocity sigma of the flight
//     feedback: auto               # closed loop: all (every correction), determined (below),
//                                  # auto (all; if that diverges, again with determined)
//     feedback_heading_sigma_deg: 2.0       # determined: the heading correction is fed back
//                                           # while its sigma is below this (or it is > 3 sigma)
//     feedback_drift_sigma_deg_per_h: 120.0 # determined: the same for each drift
#pragma once

#include <string>

#include "driftlab/ins/error_model.h"

namespace driftlab {

enum class KalmanMode { kOpenLoop, kClosedLoop };
/// Closed loop: which corrections go back into the mechanization (docs/math/kalman.md,
/// "Feedback of what is determined"). kAuto: every one; if that run diverges, the flight is
/// filtered again with kDetermined.
enum class KalmanFeedback { kAuto, kAll, kDetermined };

struct KalmanOptions {
  KalmanMode mode = KalmanMode::kClosedLoop;
  ErrorModelKind model = ErrorModelKind::kFull;
  DriftProjection projection = DriftProjection::kFull;
  /// Every real unit has accelerometer biases; unmodelled, they tilt the level and turn into a
  /// drift error in every turn (docs/flight_model.md). `false` is the paper's 8-state model.
  bool accel_bias_states = true;
  double propagation_interval_s = 0.1;
  double max_prediction_gap_s = 1.0;
  double gate_chi2 = 13.8;          ///< 99.9 % of chi-square with 2 dof; 0 disables
  double max_gate_lockout_s = 5.0;  ///< consecutive rejections before an ungated update; 0 never
  double history_interval_s = 1.0;

  double drift_sigma_deg_per_h = 5.0;
  double attitude_sigma_deg = 0.1;
  double heading_sigma_deg = 0.5;
  double velocity_sigma_mps = 0.1;
  double accel_bias_sigma_mps2 = 0.01;

  double arw_deg_per_sqrt_h = 0.005;
  double vrw_mps_per_sqrt_h = 0.01;
  double drift_rw_deg_per_h_per_sqrt_h = 0.0;
  double accel_bias_rw_mps2_per_sqrt_h = 0.0;
  double gnss_sigma_v_mps = 0.0;
  KalmanFeedback feedback = KalmanFeedback::kAuto;
  /// feedback: determined: the heading and drift corrections are fed back into the mechanization
  /// while the filter has determined them (sigma below the limit, or the estimate beyond 3
  /// sigma); otherwise they are carried in the error state. The drift limit is the heading limit
  /// over one minute (docs/math/kalman.md "Feedback of what is determined").
  double feedback_heading_sigma_deg = 2.0;
  double feedback_drift_sigma_deg_per_h = 120.0;

  /// The error model (SI) these options describe.
  ErrorModelOptions ErrorModel() const;
  /// Diagonal prior covariance of the error state (SI), n x n.
  ErrMat InitialCovariance() const;
  /// The gate as used by the filter (infinity when disabled).
  double GateChi2() const;

  bool Validate(std::string* why) const;
};

}  // namespace driftlab
