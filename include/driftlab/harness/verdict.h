// A verdict per method (issue 14): may a user without truth believe the number? From the
// method's own statistics and, where the flight was cross-validated, from the held-out score:
//   failed    no estimate (the method diverged or refused; its drift is null, never a number);
//   doubtful  an estimate with a stated reason not to trust it (e.g. a mean NIS far above its
//             expectation, most GNSS rejected, gate lock-outs, a sigma the fold spread
//             contradicts, a prediction of the withheld GNSS no better than the raw gyros);
//   ok        none of these.
// The thresholds are constants here, documented in docs/validation.md.
#pragma once

#include <string>
#include <vector>

#include "driftlab/core/flight.h"
#include "driftlab/estimators/estimator.h"
#include "driftlab/harness/heldout_validation.h"

namespace driftlab {

enum class VerdictLevel { kOk, kDoubtful, kFailed };

struct Verdict {
  VerdictLevel level = VerdictLevel::kOk;
  std::vector<std::string> reasons;  ///< empty for ok
  /// Per axis, the sigma the data support where they contradict the method's own (the held-out
  /// folds spread by more than kVerdictSigmaSpreadRatio times it): the fold spread, which the
  /// comparison reports instead. NaN where the method's sigma stands.
  Vec3 sigma_b = Vec3::Constant(kNaN);
};

/// "ok", "doubtful", "failed".
const char* VerdictName(VerdictLevel level);

/// A mean GNSS NIS (2 dof, 2 expected) above this is doubtful.
inline constexpr double kVerdictMaxMeanNis = 4.0;
/// More than this fraction of the GNSS epochs rejected (gated, down-weighted) is doubtful.
inline constexpr double kVerdictMaxRejectedFraction = 0.2;
/// A sigma outside [1/k, k] times the held-out fold spread is doubtful.
inline constexpr double kVerdictSigmaSpreadRatio = 2.0;
/// A drift beyond this many prior sigmas of the flight model is doubtful.
inline constexpr double kVerdictMaxPriorSigmas = 5.0;

/// Judge one method's estimate. `heldout` is its held-out row (nullptr without validation),
/// `raw` the row of the raw gyros (nullptr without validation).
Verdict JudgeEstimate(const DriftEstimate& estimate, const Flight& flight,
                      const HeldOutRow* heldout, const HeldOutRow* raw);

}  // namespace driftlab
