#pragma once
// Is the drift constant over the flight? The factor graph fits one constant drift to the whole
// flight, and its sigma holds only if the drift is constant: a MEMS gyro whose bias moves with
// warm-up, temperature or vibration gives a precise-looking compromise. The check solves the
// flight's two halves apart (split at the node nearest the middle of the GNSS span, the second
// half starting from the whole flight's smoothed state there) and compares their drifts, axis
// by axis, with a chi-square at 1 %. Where they disagree the drift is not constant at the level
// of its sigma: the whole-flight value stays, its sigma becomes the random-effects sigma of the
// two halves (the between-halves variance tau^2 from the chi-square joins each half's variance,
// as the static method combines its segments), and a warning says so, which makes the verdict
// doubtful. A half that gives no estimate leaves the sigma as it is, with a note.
#include "driftlab/core/flight.h"
#include "driftlab/estimators/smoother_options.h"
#include "driftlab/solvers/smoother_estimator.h"

namespace driftlab::solvers {

/// Runs the check on a converged factor-graph run of `flight` and amends its estimate (sigmas,
/// history, covariance, notes, figures and summary). Never throws for the data: a half that
/// cannot be solved is reported in a note.
void CheckDriftConstancy(const Flight& flight, const SmootherOptions& options, SmootherRun* run);

}  // namespace driftlab::solvers
