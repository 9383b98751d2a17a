// Method 3: the iterated batch least-squares smoother (docs/design.md section 5.3). Each iteration
// runs the mechanization with the current gyro (and accelerometer) correction and initial state,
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

/// One epoch of the last linearisation, as the report and the refinement need it.
struct SmoothedEpoch {
  TimeNs t_ns = 0;
  bool has_measurement = false;
  Eigen::Vector2d z = Eigen::Vector2d::Zero();  ///< V_INS - V_GNSS (E, N), m/s
  Eigen::Matrix2d R = Eigen::Matrix2d::Identity();
  double heading_rad = 0.0;                                             ///< INS heading
  Eigen::Matrix<double, 5, 1> e = Eigen::Matrix<double, 5, 1>::Zero();  ///< smoothed error
};

/// The prior [e_0; c] from the options' sigmas (mean zero), n = 8 or 10 states.
SmootherPrior MakePrior(const SmootherOptions& options);

/// Everything one smoother run produced: the estimate and what the refinement needs.
struct SmootherRun {
  DriftEstimate estimate;
  Vec3 drift_b = Vec3::Zero();       ///< final gyro correction, rad/s (finite even if not
                                     ///< determined: what the last solve gave)
  Vec3 accel_bias_b = Vec3::Zero();  ///< final accelerometer correction (x, y), m/s^2
  NavState initial;                  ///< the corrected initial state
  /// The epochs of the last linearisation (made with the `applied_*` corrections) with that
  /// solve's smoothed errors e_k: the refinement corrects that trajectory with them.
  TimeNs t0_ns = 0;
  std::vector<SmoothedEpoch> epochs;
  ErrVec last_initial;  ///< [e_0; c] of that solve
  Vec3 applied_drift_b = Vec3::Zero(), applied_accel_bias_b = Vec3::Zero();
  NavState applied_initial;
  Eigen::MatrixXd covariance_c;  ///< covariance of c (kC x kC) from ceres::Covariance
  /// The same from the block elimination of J^T J (BatchSmoother::MarginalInformation).
  Eigen::MatrixXd covariance_c_elimination;
  DriftObservability observability;
  /// formulation factor_graph: the smoothed navigation state at every node (the initial time
  /// first); empty for the linear formulation.
  std::vector<NavState> nodes;
  int iterations = 0;
  bool converged = false;
};

/// Run the iterated smoother on a flight with the given options.
/// Throws InputError for invalid options; never prints.
SmootherRun RunSmoother(const Flight& flight, const SmootherOptions& options);

class SmootherEstimator : public DriftEstimator {
 public:
  explicit SmootherEstimator(const SmootherOptions& options) : options_(options) {}
  std::string name() const override { return "smoother"; }
  DriftEstimate Run(const Flight& flight) override;
  void SetSigmaChecks(bool on) override { sigma_checks_ = on; }
  const SmootherOptions& options() const { return options_; }

 private:
  SmootherOptions options_;
  bool sigma_checks_ = true;
};

}  // namespace driftlab::solvers
