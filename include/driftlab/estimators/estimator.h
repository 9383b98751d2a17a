// The one interface all three drift estimators share (docs/design.md section 5): one Flight in, one
// DriftEstimate out, so the comparison harness treats the Kalman filter, the compensation loop
// and the smoother alike.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "driftlab/core/flight.h"

namespace driftlab {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One point of the drift history. Components a method does not estimate at that time are NaN
/// (e.g. the compensation loop in a manoeuvre, or its z axis always).
struct DriftHistorySample {
  TimeNs t_ns = 0;
  Vec3 drift_b = Vec3::Constant(kNaN);  ///< rad/s, body RFU
  Vec3 sigma_b = Vec3::Constant(kNaN);  ///< 1-sigma, rad/s (NaN where the method has none)
};

/// One measurement epoch seen by an estimator.
struct InnovationSample {
  TimeNs t_ns = 0;
  double innov_e_mps = 0.0, innov_n_mps = 0.0;  ///< z - H x (or the raw mismatch)
  double nis = kNaN;                            ///< normalised innovation squared
  bool used = true;                             ///< false: gated out or not applicable
};

struct EstimatorDiagnostics {
  long gnss_epochs = 0;  ///< GNSS epochs offered
  long updates = 0;      ///< epochs used
  long rejected = 0;     ///< epochs rejected (gating, robust loss, manoeuvre...)
  std::vector<InnovationSample> innovations;
  /// Further named figures for summary.json (counts, iterations, cost...).
  std::vector<std::pair<std::string, double>> figures;
  /// Human-readable remarks (observability, convergence, caveats).
  std::vector<std::string> notes;
};

struct DriftEstimate {
  std::string method;
  std::vector<DriftHistorySample> history;
  Vec3 drift_b = Vec3::Constant(kNaN);  ///< final estimate, rad/s (NaN: axis not estimated)
  Vec3 sigma_b = Vec3::Constant(kNaN);  ///< its 1-sigma, rad/s
  /// Optional initial attitude / velocity error estimate (smoother): Phi (rad) and dV (m/s).
  bool has_initial_error = false;
  Vec3 initial_phi_n = Vec3::Zero();
  Vec3 initial_dv_n = Vec3::Zero();
  EstimatorDiagnostics diagnostics;
  double wall_s = 0.0;
  std::string summary;  ///< a few lines a person can read
};

/// Whether the method gave an estimate at all: some axis has a finite drift (a failed, diverged
/// or unsettled run reports NaN on every axis).
inline bool HasEstimate(const DriftEstimate& e) { return e.drift_b.array().isFinite().any(); }

/// Why a final estimate is not a number that may be reported, or "" when it is one: on each
/// axis the drift and its sigma are both finite (sigma >= 0) or both NaN (the axis is not
/// estimated). A method that estimates every axis (the Kalman filter) also checks that it did:
/// a NaN from an overflow must never reach summary.json as a `null` that reads like "not
/// estimated".
inline std::string NumericalFailure(const DriftEstimate& e, bool every_axis = false) {
  int estimated = 0;
  for (int i = 0; i < 3; ++i) {
    const bool d = std::isfinite(e.drift_b(i)), s = std::isfinite(e.sigma_b(i));
    if (d && s && e.sigma_b(i) >= 0.0) {
      ++estimated;
    } else if (!(std::isnan(e.drift_b(i)) && std::isnan(e.sigma_b(i)))) {
      return "axis " + std::string(1, "xyz"[i]) + " has a drift of " +
             std::to_string(e.drift_b(i)) + " rad/s with a sigma of " +
             std::to_string(e.sigma_b(i)) + " (a numerical failure)";
    }
  }
  if (every_axis && estimated < 3) return "an axis has no finite estimate (a numerical failure)";
  return "";
}

class DriftEstimator {
 public:
  virtual ~DriftEstimator() = default;
  /// The method name used in summary.json and file names: kalman, kalman_rts, compensation, static,
  /// smoother.
  virtual std::string name() const = 0;
  /// Estimate the gyro drifts of one flight. Throws InputError for configurations it cannot
  /// run; never prints.
  virtual DriftEstimate Run(const Flight& flight) = 0;
  /// Whether Run also makes the checks that change only the reported sigma, never the drift
  /// (the smoother's drift-constancy check): the held-out folds use the drift alone, and turn
  /// them off. On by default.
  virtual void SetSigmaChecks(bool /*on*/) {}
};

}  // namespace driftlab
