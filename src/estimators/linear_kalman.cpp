// Plain linear Kalman filter (Joseph-form update, chi-square gate on the NIS) and RTS pass over a
// LinearizedFlight. No tuning happens here: the model, noise and prior are all inputs.
#include "driftlab/estimators/linear_kalman.h"

#include <Eigen/Cholesky>

#include "driftlab/estimators/kalman_rts.h"

namespace driftlab {

LinearKalmanResult RunLinearKalman(const LinearizedFlight& lin, const ErrVec& x0, const ErrMat& P0,
                                   const LinearKalmanOptions& options) {
  const int n = lin.num_states();
  const size_t N = lin.epochs.size();
  const auto H = VelocityMeasurementMatrix(n);
  const ErrMat I = ErrMat::Identity(n, n);

  LinearKalmanResult r;
  r.x_filt.reserve(N);
  r.P_filt.reserve(N);
  std::vector<ErrVec> x_pred;
  if (options.smooth) x_pred.reserve(N);

  ErrVec x = x0;
  ErrMat P = P0;
  for (const LinearizedEpoch& e : lin.epochs) {
    // Prediction: x = A x, P = A P A^T + Qd.
    x = e.A * x;
    P = e.A * P * e.A.transpose() + e.Qd;
    P = 0.5 * (P + P.transpose());
    if (options.smooth) x_pred.push_back(x);

    if (e.has_measurement) {
      // Innovation y = z - H x, S = H P H^T + R, NIS = y^T S^-1 y.
      const Eigen::Vector2d y = e.z - H * x;
      const Eigen::Matrix2d S = H * P * H.transpose() + e.R;
      const Eigen::LDLT<Eigen::Matrix2d> S_ldlt(S);
      const double nis = y.dot(S_ldlt.solve(y));
      InnovationSample in;
      in.t_ns = e.t_ns;
      in.innov_e_mps = y.x();
      in.innov_n_mps = y.y();
      in.nis = nis;
      in.used = !(nis > options.gate_chi2);
      if (in.used) {
        // K = P H^T S^-1; Joseph form P = (I - K H) P (I - K H)^T + K R K^T.
        const Eigen::Matrix<double, Eigen::Dynamic, 2, 0, kMaxStates, 2> PHt = P * H.transpose();
        const Eigen::Matrix<double, Eigen::Dynamic, 2, 0, kMaxStates, 2> K =
            S_ldlt.solve(PHt.transpose()).transpose();
        x += K * y;
        const ErrMat IKH = I - K * H;
        P = IKH * P * IKH.transpose() + K * e.R * K.transpose();
        P = 0.5 * (P + P.transpose());
        ++r.updates;
      } else {
        ++r.rejected;
      }
      r.innovations.push_back(in);
    }
    r.x_filt.push_back(x);
    r.P_filt.push_back(P);
  }

  if (options.smooth && N > 0) {
    std::vector<const ErrMat*> A(N), Qd(N);
    for (size_t k = 0; k < N; ++k) {
      A[k] = &lin.epochs[k].A;
      Qd[k] = &lin.epochs[k].Qd;
    }
    RtsBackwardPass(A, Qd, r.x_filt, r.P_filt, x_pred, &r.x_smooth, &r.P_smooth);
  }
  return r;
}

}  // namespace driftlab
