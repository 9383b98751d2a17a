// What `compare` runs and how it scores (YAML section `compare:`), and the one list of the
// methods driftlab has: the loader checks names against it, the CLI's registry makes them.
#pragma once

#include <string>
#include <vector>

#include "driftlab/estimators/kalman_options.h"

namespace driftlab {

/// Every method, in report order: kalman, kalman_rts, compensation, smoother, static.
const std::vector<std::string>& MethodNames();

/// compare.validation: heldout for flights without truth (auto), or always, or never.
enum class ValidationMode { kAuto, kHeldOut, kNone };

struct CompareOptions {
  std::vector<std::string> methods = {"kalman", "compensation", "smoother"};
  /// The transient ends when the estimate stays within max(2 sigma_final, this) of its
  /// reference (the truth where known, else its own final value), deg/h.
  double transient_band_deg_per_h = 0.1;
  /// Held-out GNSS validation (harness/heldout_validation.h): `auto` runs it on flights without
  /// truth (compare.validation: auto | heldout | none).
  ValidationMode validation = ValidationMode::kAuto;
  double heldout_block_s = 30.0;
  int heldout_folds = 4;
  double heldout_burn_in_s = 120.0;
  /// The filter that re-aligns the inertial system for each held-out coast: the flight's Kalman
  /// options (the CLI sets them from the flight model).
  KalmanOptions heldout_alignment;
  bool ValidationWanted(bool flight_has_truth) const {
    return validation == ValidationMode::kHeldOut ||
           (validation == ValidationMode::kAuto && !flight_has_truth);
  }
};

}  // namespace driftlab
