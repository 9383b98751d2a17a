// Method 3: the iterated batch least-squares smoother (DESIGN section 5.3). Each iteration runs
// the mechanization with the current gyro (and accelerometer) correction and initial state,
// linearises the flight (ins/linearized_flight.h), solves the factor graph (batch_smoother.h)
// and applies the estimated drifts and initial errors, until the drift update is below the
// tolerance: Gauss-Newton on the nonlinear problem.
#pragma once

#include <memory>
#include <vector>

#include "driftlab/estimators/estimator.h"
#include "driftlab/ins/linearized_flight.h"
#include "driftlab/solvers/batch_smoother.h"
#include "driftlab/solvers/drift_observability.h"

namespace driftlab::solvers {

/// The prior [e_0; c] from the options' sigmas (mean zero), n = 8 or 10 states.
SmootherPrior MakePrior(const SmootherOptions& options);

/// Everything one smoother run produced: the estimate and what the refinement needs.
struct SmootherRun {
  DriftEstimate estimate;
  Vec3 drift_b = Vec3::Zero();       ///< final gyro correction, rad/s (finite even if not
                                     ///< determined: what the last solve gave)
  Vec3 accel_bias_b = Vec3::Zero();  ///< final accelerometer correction (x, y), m/s^2
  NavState initial;                  ///< the corrected initial state
  /// The last linearisation (made with `applied_*` and `applied_initial`) and its smoothed
  /// full states [e_k; c] per epoch: the refinement corrects that trajectory with them.
  LinearizedFlight last_lin;
  std::vector<ErrVec> last_states;
  ErrVec last_initial;  ///< [e_0; c] of that solve
  Vec3 applied_drift_b = Vec3::Zero(), applied_accel_bias_b = Vec3::Zero();
  NavState applied_initial;
  Eigen::MatrixXd covariance_c;  ///< covariance of c (kC x kC) from ceres::Covariance
  /// The same from the block elimination of J^T J (BatchSmoother::MarginalInformation).
  Eigen::MatrixXd covariance_c_elimination;
  DriftObservability observability;
  int iterations = 0;
  bool converged = false;
};

/// Run the iterated smoother on a flight with the given options (flight.smoother is ignored).
/// Throws InputError for invalid options; never prints.
SmootherRun RunSmoother(const Flight& flight, const SmootherOptions& options);

class SmootherEstimator : public DriftEstimator {
 public:
  SmootherEstimator() = default;
  /// Options other than the flight's own `smoother:` section (tests).
  explicit SmootherEstimator(const SmootherOptions& options)
      : options_(std::make_unique<SmootherOptions>(options)) {}
  std::string name() const override { return "smoother"; }
  DriftEstimate Run(const Flight& flight) override;

 private:
  std::unique_ptr<SmootherOptions> options_;
};

}  // namespace driftlab::solvers
