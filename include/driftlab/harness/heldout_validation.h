// Held-out GNSS validation (issue 14): how well does a drift predict GNSS velocities that no
// method saw? A figure of merit for flights without truth, where the whole-flight before/after
// velocity RMS misleads (it rewards a drift that bends the free-inertial run towards the GNSS,
// not the true drift).
//
// The plan: after a burn-in the flight is cut into blocks of block_s; block b belongs to fold
// b mod folds. Fold f's training set is every GNSS epoch outside fold f's blocks (the burn-in is
// always training). Each method runs on each fold's training epochs; its drift is scored on the
// epochs that fold withheld.
//
// The score of a drift on a fold: the gyros are corrected by the drift and the closed-loop
// Kalman filter re-aligns the inertial system (attitude, velocity, accelerometer biases; the
// drift states frozen) from the training epochs only; at each withheld epoch the filter coasts,
// and its velocity minus the GNSS velocity is the prediction error (the withheld epochs enter
// the filter with a sigma of 1e6 m/s: they are recorded, and move nothing). So every block is a
// coast of block_s from a fresh alignment, and a wrong drift shows as an attitude error that
// grows over the coast. See docs/validation.md.
#pragma once

#include <string>
#include <vector>

#include "driftlab/core/flight.h"
#include "driftlab/estimators/estimator.h"
#include "driftlab/estimators/kalman_options.h"
#include "driftlab/ins/free_inertial.h"

namespace driftlab {

struct HeldOutOptions {
  double block_s = 30.0;     ///< length of one withheld coast
  int folds = 4;             ///< interleaved folds
  double burn_in_s = 120.0;  ///< from the initial time, always training
  int min_blocks_per_fold = 2;
  bool Validate(std::string* why) const;
};

/// Which fold withholds each GNSS epoch.
struct HeldOutPlan {
  std::vector<int> fold_of_epoch;   ///< per flight.gnss index: -1 (always training) or the fold
  std::vector<int> block_of_epoch;  ///< per flight.gnss index: -1 or the block
  int folds = 0;
  int blocks = 0;           ///< blocks holding at least one GNSS epoch
  std::string unavailable;  ///< why there is no plan ("" when there is one)
};

HeldOutPlan PlanHeldOut(const Flight& flight, const HeldOutOptions& options);

/// The flight with fold `fold`'s GNSS epochs removed (what a method is trained on).
Flight TrainingFlight(const Flight& flight, const HeldOutPlan& plan, int fold);

/// Paired comparison of a row with the best row, block by block, on the log of each block's
/// mean squared horizontal prediction error.
struct PairedComparison {
  std::string best;                  ///< the row with the smallest horizontal RMS
  int blocks = 0;                    ///< blocks both rows scored
  double mean_log_mse_ratio = 0;     ///< mean of ln(mse_row / mse_best) over those blocks
  double se_log_mse_ratio = kNaN;    ///< its standard error
  double t = kNaN;                   ///< mean / se
  bool significantly_worse = false;  ///< t above kHeldOutSignificantT (and enough blocks)
};

/// A row is significantly worse than the best when the paired t of its log MSE ratio exceeds
/// this (about 97.5 % one-sided for the 10-40 blocks of a flight).
inline constexpr double kHeldOutSignificantT = 2.0;

struct HeldOutRow {
  std::string name;
  std::vector<Vec3> drift_per_fold_b;     ///< the drift scored on each fold, rad/s
  std::vector<std::string> fold_failure;  ///< per fold: "" or why it has no drift
  double rms_e_mps = kNaN, rms_n_mps = kNaN, rms_h_mps = kNaN;  ///< h: horizontal (E and N)
  long epochs = 0;                                              ///< withheld epochs scored
  /// Jackknife standard deviation of the drift over the folds (NaN for a row that is one
  /// value, e.g. raw or onboard; NaN on an axis that is not estimated), rad/s.
  Vec3 jackknife_sigma_b = Vec3::Constant(kNaN);
  std::vector<double> block_mse_m2ps2;      ///< per block (NaN: not scored)
  std::vector<VelocityErrorSample> errors;  ///< prediction error at every scored epoch
  PairedComparison paired;
};

/// Score one drift per fold (drift_per_fold_b.size() == plan.folds; a NaN axis is not
/// corrected; a fold with a non-empty fold_failure is not scored). `align` are the filter
/// options of the re-alignment (the flight's Kalman options); the drift states are frozen.
HeldOutRow ScoreHeldOut(const Flight& flight, const HeldOutPlan& plan, const KalmanOptions& align,
                        const std::string& name, const std::vector<Vec3>& drift_per_fold_b,
                        const std::vector<std::string>& fold_failure = {});

/// Jackknife standard deviation of leave-one-fold-out estimates, per axis:
/// sqrt((n-1)/n sum (x_i - mean)^2); NaN on an axis with a NaN or fewer than 2 values.
Vec3 JackknifeSigma(const std::vector<Vec3>& per_fold_b);

/// The paired comparison of `row` with `ref` over the blocks both scored (`best` names ref).
PairedComparison ComparePaired(const HeldOutRow& row, const HeldOutRow& ref);

/// Fill every row's `paired` against the row with the smallest rms_h_mps.
void CompareWithBest(std::vector<HeldOutRow>* rows);

/// The row's verdict in words, as the compare table prints it: "best", "significantly worse
/// than the best", "not significantly worse than the best" or "not scored (no estimate)"; a row
/// scored on only some folds (the others gave no estimate) says on how many.
std::string HeldOutVerdict(const HeldOutRow& row);

/// The flight with the gyros corrected by drift_b (rad/s): each increment minus drift_b times
/// its interval (the first one's from the initial time).
Flight WithGyroCorrection(const Flight& flight, const Vec3& drift_b);

}  // namespace driftlab
