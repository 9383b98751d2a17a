// The comparison protocol (docs/design.md section 6): free-inertial run with raw gyros, every
// enabled estimator on the same flight, and for each final estimate the free-inertial run with the
// corrected gyros, with the figures of merit that go into the table.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "driftlab/estimators/estimator.h"
#include "driftlab/harness/compare_options.h"
#include "driftlab/harness/heldout_validation.h"
#include "driftlab/harness/verdict.h"
#include "driftlab/ins/free_inertial.h"

namespace driftlab {

struct MethodComparison {
  DriftEstimate estimate;
  FreeInertialResult after;     ///< free-inertial run with the estimate applied
  double transient_s = kNaN;    ///< from the start of the flight
  std::optional<Vec3> error_b;  ///< estimate - truth, rad/s (NaN on axes not estimated)
  Verdict verdict;              ///< failed: drift_b and sigma_b are NaN (null in summary.json)
};

/// The held-out GNSS validation of one comparison (harness/heldout_validation.h).
struct HeldOutValidation {
  bool ran = false;
  std::string skipped;  ///< why it did not run ("" when it ran or was not asked for)
  HeldOutOptions options;
  HeldOutPlan plan;
  /// One row per method (its name), then "raw", "static" (when the flight has stationary
  /// segments and static is not a method) and "onboard" (when the flight has an onboard bias).
  std::vector<HeldOutRow> rows;
  const HeldOutRow* Row(const std::string& name) const {
    for (const HeldOutRow& r : rows)
      if (r.name == name) return &r;
    return nullptr;
  }
};

struct ComparisonResult {
  FreeInertialResult before;
  std::vector<MethodComparison> methods;
  HeldOutValidation validation;
  double wall_s = 0.0;
};

/// Progress of long work: the step (e.g. "kalman: estimating"), its index and the step count.
using ProgressFn = std::function<void(const std::string& step, int index, int count)>;

/// Run the protocol with the given estimators (in report order).
ComparisonResult RunComparison(const Flight& flight,
                               const std::vector<std::unique_ptr<DriftEstimator>>& estimators,
                               const CompareOptions& options, const ProgressFn& progress = {});

/// The transient time of a drift history: seconds from `t0_ns` to the first sample after which
/// every estimated axis stays within max(2 sigma_final, band_floor) of `reference_b` (the truth
/// where known, else the final estimate); NaN for an empty history.
double TransientTimeS(const std::vector<DriftHistorySample>& history, TimeNs t0_ns,
                      const Vec3& reference_b, const Vec3& sigma_final_b, double band_floor_radps);

}  // namespace driftlab
