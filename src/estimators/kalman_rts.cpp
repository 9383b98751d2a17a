#include "driftlab/estimators/kalman_rts.h"

#include <Eigen/Cholesky>
#include <stdexcept>

namespace driftlab {
namespace {

// The recursion with fixed-size matrices (the state size is 8 or 10): several times faster
// than the bounded-dynamic ErrMat for the 8x8 products and the Cholesky solve.
template <int N>
void Backward(const std::vector<const ErrMat*>& A, const std::vector<const ErrMat*>& Qd,
              const std::vector<ErrVec>& x_filt, const std::vector<ErrMat>& P_filt,
              const std::vector<ErrVec>& x_pred, std::vector<ErrVec>* x_smooth,
              std::vector<ErrMat>* P_smooth) {
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  const size_t K = x_filt.size();
  Vec xs = x_filt[K - 1];
  Mat Ps = P_filt[K - 1];
  for (size_t k = K - 1; k-- > 0;) {
    const Mat Ak1 = *A[k + 1];
    const Mat Pf = P_filt[k];
    // G^T = Pp^{-1} (A Pf), since Pf and Pp are symmetric.
    const Mat APf = Ak1 * Pf;
    Mat Pp = APf * Ak1.transpose() + Mat(*Qd[k + 1]);
    Pp = 0.5 * (Pp + Pp.transpose()).eval();
    Mat Gt;
    Eigen::LLT<Mat> llt(Pp);
    if (llt.info() == Eigen::Success) {
      Gt = llt.solve(APf);
    } else {
      Gt = Pp.ldlt().solve(APf);
    }
    xs = Vec(x_filt[k]) + Gt.transpose() * (xs - Vec(x_pred[k + 1]));
    Ps = Pf + Gt.transpose() * (Ps - Pp) * Gt;
    Ps = 0.5 * (Ps + Ps.transpose()).eval();
    (*x_smooth)[k] = xs;
    (*P_smooth)[k] = Ps;
  }
}

}  // namespace

void RtsBackwardPass(const std::vector<const ErrMat*>& A, const std::vector<const ErrMat*>& Qd,
                     const std::vector<ErrVec>& x_filt, const std::vector<ErrMat>& P_filt,
                     const std::vector<ErrVec>& x_pred, std::vector<ErrVec>* x_smooth,
                     std::vector<ErrMat>* P_smooth) {
  const size_t K = x_filt.size();
  x_smooth->resize(K);
  P_smooth->resize(K);
  if (K == 0) return;
  (*x_smooth)[K - 1] = x_filt[K - 1];
  (*P_smooth)[K - 1] = P_filt[K - 1];
  const int n = static_cast<int>(x_filt[0].size());
  if (n == kNumBaseStates) {
    Backward<kNumBaseStates>(A, Qd, x_filt, P_filt, x_pred, x_smooth, P_smooth);
  } else if (n == kMaxStates) {
    Backward<kMaxStates>(A, Qd, x_filt, P_filt, x_pred, x_smooth, P_smooth);
  } else {
    throw std::logic_error("RtsBackwardPass: the error state has 8 or 10 states");
  }
}

}  // namespace driftlab
