// The residuals of the batch smoother's factor graph (docs/math/smoother.md). Every factor of
// the linearised flight is linear in its parameter blocks,
//   r = sum_i J_i x_i - b,
// with the weighting already folded into J_i and b, so the Jacobians are analytic and constant
// (checked against numeric differentiation with ceres::GradientChecker in the tests).
//
// Blocks: e = [dVE, dVN, PhiE, PhiN, PhiUP] (kErrorBlock = 5) at the initial time and at every
// epoch of the LinearizedFlight; c = [wx, wy, wz (, bx, by)] the constant drifts (rad/s) and
// optionally the horizontal accelerometer biases (m/s^2), kC = 3 or 5.
#pragma once

#include <ceres/sized_cost_function.h>

#include <Eigen/Core>

#include "driftlab/ins/error_model.h"

namespace driftlab::solvers {

inline constexpr int kErrorBlock = 5;  ///< e_k: the first five states of error_model.h

/// r = J [x_0; x_1; ...] - b for parameter blocks of sizes Ns..., J row-major kR x sum(Ns).
template <int kR, int... Ns>
class LinearResidual : public ceres::SizedCostFunction<kR, Ns...> {
 public:
  static constexpr int kCols = (Ns + ...);
  using Jacobian = Eigen::Matrix<double, kR, kCols, Eigen::RowMajor>;
  using Offset = Eigen::Matrix<double, kR, 1>;

  LinearResidual(const Jacobian& J, const Offset& b) : J_(J), b_(b) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    Eigen::Map<Offset> r(residuals);
    r = -b_;
    int col = 0, i = 0;
    for (const int n : {Ns...}) {
      r.noalias() += J_.middleCols(col, n) * Eigen::Map<const Eigen::VectorXd>(parameters[i], n);
      if (jacobians != nullptr && jacobians[i] != nullptr) {
        Eigen::Map<Eigen::Matrix<double, kR, Eigen::Dynamic, Eigen::RowMajor>>(
            jacobians[i], kR, n) = J_.middleCols(col, n);
      }
      col += n;
      ++i;
    }
    return true;
  }

  const Jacobian& J() const { return J_; }
  const Offset& b() const { return b_; }

 private:
  const Jacobian J_;
  const Offset b_;
};

/// Square-root information of a covariance: W with W^T W = P^-1 (W = L^-1, P = L L^T).
/// Throws std::invalid_argument if P is not positive definite.
template <int N>
Eigen::Matrix<double, N, N> SqrtInformation(const Eigen::Matrix<double, N, N>& P);

/// Prior on a block x of size N: r = W (x - mean), W diagonal = 1/sigma (0 where sigma == 0:
/// no prior on that component, its row stays zero).
template <int N>
class PriorResidual : public LinearResidual<N, N> {
 public:
  using LinearResidual<N, N>::LinearResidual;
  static PriorResidual* Create(const Eigen::Matrix<double, N, 1>& mean,
                               const Eigen::Matrix<double, N, 1>& sigma);
};

/// Dynamics between consecutive epochs, with A_k partitioned as [A_ee A_ec; 0 I] (the constant
/// block propagates as identity):
///   r = Q_ee^-1/2 (e_k - A_ee e_{k-1} - A_ec c),    parameter blocks (e_{k-1}, e_k, c).
template <int kC>
class DynamicsResidual : public LinearResidual<kErrorBlock, kErrorBlock, kErrorBlock, kC> {
 public:
  using LinearResidual<kErrorBlock, kErrorBlock, kErrorBlock, kC>::LinearResidual;
  /// A, Qd: the full-state transition and process noise of the epoch (n = 5 + kC).
  static DynamicsResidual* Create(const ErrMat& A, const ErrMat& Qd);
};

/// GNSS velocity mismatch at an epoch: r = R^-1/2 (H e_k - z_k), H = [I_2 0].
class VelocityResidual : public LinearResidual<2, kErrorBlock> {
 public:
  using LinearResidual<2, kErrorBlock>::LinearResidual;
  static VelocityResidual* Create(const Eigen::Vector2d& z, const Eigen::Matrix2d& R);
};

/// Q = 0 mode: e_k = Phi_k e_0 + Gamma_k c exactly, so the mismatch is
///   r = R^-1/2 (H Phi_k e_0 + H Gamma_k c - z_k),    parameter blocks (e_0, c),
/// with [Phi_k Gamma_k] the first five rows of A_k ... A_1 A_0.
template <int kC>
class ZeroNoiseVelocityResidual : public LinearResidual<2, kErrorBlock, kC> {
 public:
  using LinearResidual<2, kErrorBlock, kC>::LinearResidual;
  /// T: the first five rows of the accumulated transition (5 x (5 + kC)).
  static ZeroNoiseVelocityResidual* Create(const Eigen::Matrix<double, kErrorBlock, 5 + kC>& T,
                                           const Eigen::Vector2d& z, const Eigen::Matrix2d& R);
};

}  // namespace driftlab::solvers
