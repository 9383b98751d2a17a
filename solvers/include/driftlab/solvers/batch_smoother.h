// One linear solve of the batch smoother on a LinearizedFlight (docs/math/smoother.md): the
// factor graph over the whole flight in Ceres, its solution, the ceres::Covariance of the
// constant block and of e_0, and the information of the constant block with the error states
// marginalised (for the observability report and the rank test).
//
// Unknowns: e_0 at lin.t0_ns and e_k at every epoch (e = [dVE, dVN, PhiE, PhiN, PhiUP]) and one
// constant block c = [wx, wy, wz (, bx, by)]. Cost (all terms linear in the unknowns):
//   |W_0 ([e_0; c] - prior.mean)|^2                                   (prior)
// + sum_k |Q_ee,k^-1/2 (e_k - A_ee,k e_{k-1} - A_ec,k c)|^2           (dynamics)
// + sum_k rho(|R_k^-1/2 (H e_k - z_k)|^2)                             (GNSS velocity, robust)
// With process_noise: zero the dynamics are constraints: e_k = Phi_k e_0 + Gamma_k c, and the
// only unknowns are e_0 and c (a small dense problem).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "driftlab/estimators/smoother_options.h"
#include "driftlab/ins/linearized_flight.h"

namespace ceres {
class CostFunction;
class Problem;
class LossFunction;
}  // namespace ceres

namespace driftlab::solvers {

/// Gaussian prior on the full state at the initial time, [e_0; c].
struct SmootherPrior {
  ErrVec mean;   ///< n
  ErrVec sigma;  ///< n, 1-sigma; 0 = no prior on that component
};

struct BatchSolveReport {
  int ceres_iterations = 0;
  double initial_cost = 0.0, final_cost = 0.0;
  std::string ceres_message;
  std::string ceres_report;  ///< Ceres' FullReport() of the last solve
  double build_s = 0.0, solve_s = 0.0;
  long parameters = 0, residual_blocks = 0;
};

struct ConstantCovariance {
  bool ok = false;       ///< ceres::Covariance succeeded (false: rank deficient)
  Eigen::MatrixXd cc;    ///< kC x kC, covariance of c
  Eigen::MatrixXd e0;    ///< 5 x 5, covariance of e_0
  Eigen::MatrixXd e0_c;  ///< 5 x kC
  std::string message;
  double wall_s = 0.0;
};

class BatchSmoother {
 public:
  /// Builds the problem. Throws std::runtime_error if Ceres lacks SuiteSparse, and
  /// std::invalid_argument if the flight and the prior disagree in size. The factors copy what
  /// they need: with process noise `lin` may be released once the smoother is built; with
  /// process_noise zero it must outlive Solve() and Propagate().
  BatchSmoother(const LinearizedFlight& lin, const SmootherPrior& prior,
                const SmootherOptions& options);
  ~BatchSmoother();
  BatchSmoother(const BatchSmoother&) = delete;
  BatchSmoother& operator=(const BatchSmoother&) = delete;

  /// Start the solver from [e_0; c] and [e_k; c] per epoch instead of zero (a relinearisation
  /// warm start). Ignored if the sizes do not match the flight.
  void SetStartingPoint(const ErrVec& x0, const std::vector<ErrVec>& states);

  /// Trust region of the outer (relinearisation) iteration: a damping prior of sigma_rad on the
  /// initial attitude step [PhiE, PhiN, PhiUP] of e_0 (the unknown e_0 is the step from the
  /// current linearisation point). sigma_rad <= 0 removes it. Not part of the model: used only
  /// for a step that would leave the linearisation's domain, never at the final solve.
  void SetAttitudeStepDamping(double sigma_rad);

  /// Solve; throws std::runtime_error if Ceres returns no usable solution. max_iterations > 0
  /// caps the Ceres iterations below the options' (a coarse step of the outer iteration).
  const BatchSolveReport& Solve(int max_iterations = 0);

  int num_constants() const { return kc_; }
  bool zero_noise() const { return zero_noise_; }
  /// The solution: [e_0; c] at lin.t0_ns, and [e_k; c] at every epoch of the flight.
  ErrVec Initial() const;
  const std::vector<ErrVec>& States() const { return states_; }
  size_t num_epochs() const { return num_epochs_; }
  /// The model's response at every epoch to a change dx0 of [e_0; c]: dx_k = A_k dx_k-1, taken
  /// from the dynamics factors (A_ee = -W^-1 J_prev, A_ec = -W^-1 J_c with W = J_k).
  std::vector<ErrVec> Propagate(const ErrVec& dx0) const;
  Eigen::VectorXd Constants() const;

  /// ceres::Covariance of c and e_0 (SPARSE_QR on SuiteSparse; DENSE_SVD with Q = 0).
  ConstantCovariance Covariance() const;
  /// Information of [e_0; c] ((5 + kC) square) with e_1 ... e_N marginalised, at the solution
  /// (robust weights applied as Ceres applies them): J^T J of the problem's Jacobian, reduced
  /// by block elimination from the last epoch back (the graph is a chain, so this is O(N)).
  /// An independent route to the covariance, and the drift information for the observability
  /// report even where the Jacobian is rank deficient.
  Eigen::MatrixXd MarginalInformation() const;

 private:
  void Build(const LinearizedFlight& lin, const SmootherPrior& prior);
  std::vector<double*> ErrorBlocks() const;

  SmootherOptions options_;
  int n_ = 0, kc_ = 3;
  bool zero_noise_ = false;
  const LinearizedFlight* lin_ = nullptr;  // used with process_noise zero only
  size_t num_epochs_ = 0;
  std::vector<const ceres::CostFunction*> dynamics_;  // one per epoch (owned by the problem)
  std::vector<double> e_;  // 5 per block: the initial time, then every epoch (Q > 0 only)
  std::vector<double> c_;
  std::unique_ptr<ceres::LossFunction> loss_;
  std::unique_ptr<ceres::Problem> problem_;
  std::vector<ErrVec> states_;
  BatchSolveReport report_;
  void* damping_id_ = nullptr;  // ceres::ResidualBlockId of the attitude step damping
};

}  // namespace driftlab::solvers
