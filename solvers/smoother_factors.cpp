#include "driftlab/solvers/smoother_factors.h"

#include <Eigen/Cholesky>
#include <stdexcept>
#include <string>

namespace driftlab::solvers {

template <int N>
Eigen::Matrix<double, N, N> SqrtInformation(const Eigen::Matrix<double, N, N>& P) {
  // P = L L^T  =>  P^-1 = L^-T L^-1 = W^T W with W = L^-1 (lower triangular).
  const Eigen::LLT<Eigen::Matrix<double, N, N>> llt(0.5 * (P + P.transpose()));
  if (llt.info() != Eigen::Success)
    throw std::invalid_argument("smoother: a noise covariance is not positive definite");
  Eigen::Matrix<double, N, N> W = Eigen::Matrix<double, N, N>::Identity();
  llt.matrixL().solveInPlace(W);
  return W;
}

template Eigen::Matrix<double, 2, 2> SqrtInformation<2>(const Eigen::Matrix<double, 2, 2>&);
template Eigen::Matrix<double, 5, 5> SqrtInformation<5>(const Eigen::Matrix<double, 5, 5>&);

template <int N>
PriorResidual<N>* PriorResidual<N>::Create(const Eigen::Matrix<double, N, 1>& mean,
                                           const Eigen::Matrix<double, N, 1>& sigma) {
  typename PriorResidual<N>::Jacobian W = PriorResidual<N>::Jacobian::Zero();
  for (int i = 0; i < N; ++i) W(i, i) = sigma(i) > 0.0 ? 1.0 / sigma(i) : 0.0;
  return new PriorResidual<N>(W, W * mean);
}

template class PriorResidual<3>;
template class PriorResidual<5>;

template <int kC>
DynamicsResidual<kC>* DynamicsResidual<kC>::Create(const ErrMat& A, const ErrMat& Qd) {
  constexpr int n = kErrorBlock + kC;
  if (A.rows() != n || Qd.rows() != n)
    throw std::invalid_argument("smoother: transition size " + std::to_string(A.rows()) +
                                " does not match the constant block (" + std::to_string(n) + ")");
  const Eigen::Matrix<double, kErrorBlock, kErrorBlock> Q_ee = Qd.topLeftCorner(5, 5);
  const Eigen::Matrix<double, kErrorBlock, kErrorBlock> W = SqrtInformation<5>(Q_ee);
  typename DynamicsResidual<kC>::Jacobian J;
  J.template middleCols<kErrorBlock>(0) = -W * A.topLeftCorner(5, 5);         // d r / d e_{k-1}
  J.template middleCols<kErrorBlock>(kErrorBlock) = W;                        // d r / d e_k
  J.template middleCols<kC>(2 * kErrorBlock) = -W * A.topRightCorner(5, kC);  // d r / d c
  return new DynamicsResidual<kC>(J, DynamicsResidual<kC>::Offset::Zero());
}

template class DynamicsResidual<3>;
template class DynamicsResidual<5>;

VelocityResidual* VelocityResidual::Create(const Eigen::Vector2d& z, const Eigen::Matrix2d& R) {
  const Eigen::Matrix2d W = SqrtInformation<2>(R);
  Jacobian J = Jacobian::Zero();
  J.leftCols<2>() = W;  // H = [I_2 0]
  return new VelocityResidual(J, W * z);
}

template <int kC>
ZeroNoiseVelocityResidual<kC>* ZeroNoiseVelocityResidual<kC>::Create(
    const Eigen::Matrix<double, kErrorBlock, 5 + kC>& T, const Eigen::Vector2d& z,
    const Eigen::Matrix2d& R) {
  const Eigen::Matrix2d W = SqrtInformation<2>(R);
  typename ZeroNoiseVelocityResidual<kC>::Jacobian J = W * T.template topRows<2>();  // W H T
  return new ZeroNoiseVelocityResidual<kC>(J, W * z);
}

template class ZeroNoiseVelocityResidual<3>;
template class ZeroNoiseVelocityResidual<5>;

}  // namespace driftlab::solvers
