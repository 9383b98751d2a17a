#include "driftlab/estimators/kalman_update.h"

#include <Eigen/Cholesky>

namespace driftlab {

InnovationSample KalmanVelocityUpdate(const Eigen::Vector2d& z, const Eigen::Matrix2d& R,
                                      double gate_chi2, ErrVec* x_io, ErrMat* P_io) {
  ErrVec& x = *x_io;
  ErrMat& P = *P_io;
  const int n = static_cast<int>(x.size());
  // H selects dVE, dVN (offsets 0 and 1), so H P H^T and P H^T are blocks of P.
  static_assert(kDVE == 0 && kDVN == 1, "H = [I_2 0] assumes dV first");
  const Eigen::Vector2d y = z - x.head<2>();
  const Eigen::Matrix2d S = P.topLeftCorner<2, 2>() + R;
  const Eigen::LDLT<Eigen::Matrix2d> S_ldlt(S);
  InnovationSample in;
  in.innov_e_mps = y.x();
  in.innov_n_mps = y.y();
  in.nis = y.dot(S_ldlt.solve(y));
  in.used = !(in.nis > gate_chi2);
  if (!in.used) return in;
  using GainMat = Eigen::Matrix<double, Eigen::Dynamic, 2, 0, kMaxStates, 2>;
  const GainMat PHt = P.leftCols<2>();
  const GainMat K = S_ldlt.solve(PHt.transpose()).transpose();
  x += K * y;
  ErrMat IKH = ErrMat::Identity(n, n);
  IKH.leftCols<2>() -= K;
  P = IKH * P * IKH.transpose() + K * R * K.transpose();
  P = 0.5 * (P + P.transpose());
  return in;
}

InnovationSample KalmanVelocityUpdate(const Eigen::Vector2d& z, const Eigen::Matrix2d& R,
                                      TimeNs t_ns, const ErrMat& P0, GateLockout* gate, ErrVec* x,
                                      ErrMat* P) {
  if (gate->LockedOut(t_ns)) *P += P0;
  InnovationSample in = KalmanVelocityUpdate(z, R, gate->GateAt(t_ns), x, P);
  gate->Record(t_ns, in.used);
  in.t_ns = t_ns;
  return in;
}

}  // namespace driftlab
