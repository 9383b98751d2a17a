#include "driftlab/estimators/kalman_rts.h"

#include <Eigen/Cholesky>

namespace driftlab {

void RtsBackwardPass(const std::vector<const ErrMat*>& A, const std::vector<const ErrMat*>& Qd,
                     const std::vector<ErrVec>& x_filt, const std::vector<ErrMat>& P_filt,
                     const std::vector<ErrVec>& x_pred, std::vector<ErrVec>* x_smooth,
                     std::vector<ErrMat>* P_smooth) {
  const size_t N = x_filt.size();
  x_smooth->assign(x_filt.begin(), x_filt.end());
  P_smooth->assign(P_filt.begin(), P_filt.end());
  if (N < 2) return;
  for (size_t k = N - 1; k-- > 0;) {
    const ErrMat& Ak1 = *A[k + 1];
    const ErrMat& Pf = P_filt[k];
    ErrMat Pp = Ak1 * Pf * Ak1.transpose() + *Qd[k + 1];
    Pp = 0.5 * (Pp + Pp.transpose());
    // G^T = Pp^{-1} (A Pf), since Pf and Pp are symmetric.
    const ErrMat APf = Ak1 * Pf;
    ErrMat Gt;
    Eigen::LLT<ErrMat> llt(Pp);
    if (llt.info() == Eigen::Success) {
      Gt = llt.solve(APf);
    } else {
      Gt = Pp.ldlt().solve(APf);
    }
    const ErrMat G = Gt.transpose();
    (*x_smooth)[k] = x_filt[k] + G * ((*x_smooth)[k + 1] - x_pred[k + 1]);
    ErrMat Ps = Pf + G * ((*P_smooth)[k + 1] - Pp) * Gt;
    (*P_smooth)[k] = 0.5 * (Ps + Ps.transpose());
  }
}

}  // namespace driftlab
