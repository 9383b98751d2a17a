// Options of the compensation (Schuler-loop feedback) estimator (method 2), YAML `compensation:`.
// Human units in the keys (deg/s, m/s^2, s, Hz); the estimator converts them once.
// The loop equations, signs and the reasons for the defaults: docs/conventions.md.
#pragma once

#include <string>

#include "driftlab/ins/error_model.h"
#include "driftlab/io/strict_yaml.h"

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

/// What the rate feedback w_c does while the loop is open (manoeuvre or GNSS outage; the
/// specific-force feedback f_c is zero then).
enum class OpenLoopRate {
  /// Keep compensating with the last body-frame drift estimate (low-passed), rotated with the
  /// current attitude: w_c_n = P(C_n_b) d_hold_b. Default.
  kHoldBody,
  /// w_c_n = 0: the platform drifts freely with the full gyro drift.
  kZero,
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
  OpenLoopRate open_loop_rate = OpenLoopRate::kHoldBody;
  /// Time constant of the low-pass of the body-frame estimate that is held while open, s.
  double hold_tau_s = 30.0;
  /// Batch length of the batch-means standard error, s (batches never span a gap).
  double batch_s = 100.0;
  /// Rate of the history rows, Hz (rows are taken at the first IMU step at or after each
  /// grid time; GNSS-rate or faster gives one row per IMU step on the grid).
  double history_rate_hz = 1.0;
  CompensationHistory history = CompensationHistory::kRunningMean;

  bool Validate(std::string* why) const;
};

/// Read `compensation:` strictly (unknown keys are errors); ranges are checked by Validate.
void LoadCompensationOptions(io::YamlMap& m, CompensationOptions* o);

}  // namespace driftlab
