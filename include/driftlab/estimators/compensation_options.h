// Options of the compensation (Schuler-loop feedback) estimator (method 2), YAML `compensation:`.
// Human units in the keys (deg/s, m/s^2, s, Hz); the estimator converts them once.
// The loop equations, signs and the reasons for the defaults: docs/conventions.md.
#pragma once

#include <string>

#include "driftlab/ins/error_model.h"

namespace driftlab {

/// Manoeuvre detection (estimators/manoeuvre_detector.h). A manoeuvre starts when either
/// low-passed signal exceeds its `on` threshold and ends when both are below their `off`
/// thresholds (hysteresis: off <= on).
struct ManoeuvreOptions {
  bool enabled = true;
  /// |w_nb_b|: the body's angular rate relative to the navigation frame (turns, roll-ins,
  /// pull-ups), deg/s.
  double turn_rate_on_deg_s = 1.0;
  double turn_rate_off_deg_s = 0.5;
  /// Horizontal kinematic acceleration |a_h| of the vehicle, m/s^2.
  double horiz_accel_on_mps2 = 0.5;
  double horiz_accel_off_mps2 = 0.25;
  /// Time constant of the first-order low-pass applied to both signals before thresholding.
  double filter_tau_s = 1.0;
};

/// The feedback while the loop is open (manoeuvre or GNSS outage). See docs/conventions.md for
/// the numbers behind the default.
enum class OpenLoopFeedback {
  /// Hold both feedbacks at what the closed loop had settled to: w_c_n = P(C_n_b) d_hold_b, the
  /// body-frame estimate (the running mean once there is one) rotated with the current attitude,
  /// and f_c_n = the recent mean of f_c (it balances the standing tilt Phi = 2 (C d) / K1 that
  /// the loop keeps, so dropping it would accelerate the INS at g Phi). No new GNSS feedback.
  kHold,
  /// f_c = 0 and w_c = 0: the platform drifts with the full gyro drift and the standing tilt.
  kZero,
  /// The paper's literal reading: K1 = 0 (f_c = 0), the rate feedback w_c = K2 dV keeps running
  /// on the manoeuvre's GNSS epochs (an undamped loop, s^2 + g K2 = 0, period 89 s at K1 = 0.1);
  /// in outages the last w_c_n is held.
  kK1Zero,
};

/// What the history's drift_b(t) shows.
enum class CompensationHistory {
  /// The mean of the usable samples so far (what the correction would be if the flight ended
  /// at t), with its batch-means standard error. Default.
  kRunningMean,
  /// The loop's instantaneous output P^T w_c_n at each history sample (the paper's fig. 3).
  kRaw,
};

struct CompensationOptions {
  /// Gain of the specific-force feedback f_c = -K1 dV, 1/s. K2 = K1^2 / (2 g) (damping
  /// 1/sqrt(2)) is derived, not configured; the envelope time constant is 2 / K1.
  double k1_per_s = 0.1;
  /// Body projection of the rate feedback: full C_n_b, or the paper's heading-only form.
  DriftProjection projection = DriftProjection::kFull;
  ManoeuvreOptions manoeuvre;
  /// Samples enter the mean only after the loop has been closed this long (after the start,
  /// each manoeuvre and each outage), s. 60 s = 3 envelope time constants at K1 = 0.1.
  double settle_s = 60.0;
  /// The loop opens when no GNSS epoch arrived for longer than this, s; 0 = automatic
  /// (3 x the median GNSS interval of the flight).
  double gnss_gap_s = 0.0;
  OpenLoopFeedback open_loop = OpenLoopFeedback::kHold;
  /// Time constant of the exponentially weighted means held while open (f_c always; the body
  /// estimate until the first usable epoch), s.
  double hold_tau_s = 30.0;
  /// Batch length of the batch-means standard error, s (batches never span a gap).
  double batch_s = 100.0;
  /// Rate of the history rows, Hz (rows are taken at the first IMU step at or after each
  /// grid time; GNSS-rate or faster gives one row per IMU step on the grid).
  double history_rate_hz = 1.0;
  CompensationHistory history = CompensationHistory::kRunningMean;

  bool Validate(std::string* why) const;
};

}  // namespace driftlab
