#include "driftlab/estimators/kalman_rts.h"

#include <Eigen/Cholesky>
#include <stdexcept>

namespace driftlab {
namespace {

// The recursion with fixed-size matrices (the state size is 8 or 10): several times faster
// than the bounded-dynamic ErrMat for the 8x8 products and the Cholesky solve. Source::Load(k,
// ...) gives A_{k+1}, Qd_{k+1}, x_p_{k+1} and x_f_k, P_f_k; Source::LoadLast the filtered state
// of the last epoch; emit(k, x_s, P_s) takes the smoothed state of each epoch, last first.
template <int N, class Source, class Emit>
void Backward(size_t K, const Source& src, Emit&& emit) {
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  Vec xs;
  Mat Ps;
  src.LoadLast(K, &xs, &Ps);
  emit(K - 1, xs, Ps);
  Mat Ak1, Qdk1, Pf;
  Vec xpk1, xf;
  for (size_t k = K - 1; k-- > 0;) {
    src.Load(k, &Ak1, &Qdk1, &xpk1, &xf, &Pf);
    // G^T = Pp^{-1} (A Pf), since Pf and Pp are symmetric.
    const Mat APf = Ak1 * Pf;
    Mat Pp = APf * Ak1.transpose() + Qdk1;
    Pp = 0.5 * (Pp + Pp.transpose()).eval();
    Mat Gt;
    Eigen::LLT<Mat> llt(Pp);
    if (llt.info() == Eigen::Success) {
      Gt = llt.solve(APf);
    } else {
      Gt = Pp.ldlt().solve(APf);
    }
    xs = xf + Gt.transpose() * (xs - xpk1);
    Ps = Pf + Gt.transpose() * (Ps - Pp) * Gt;
    Ps = 0.5 * (Ps + Ps.transpose()).eval();
    emit(k, xs, Ps);
  }
}

/// The filtered states and the predictions kept in vectors, whatever holds A and Qd.
struct FilteredVectors {
  const std::vector<ErrVec>& x_filt;
  const std::vector<ErrMat>& P_filt;
  const std::vector<ErrVec>& x_pred;

  template <class Mat, class Vec>
  void LoadLast(size_t K, Vec* xf, Mat* Pf) const {
    *xf = x_filt[K - 1];
    *Pf = P_filt[K - 1];
  }
  template <class Mat, class Vec>
  void LoadStates(size_t k, Vec* xpk1, Vec* xf, Mat* Pf) const {
    *xpk1 = x_pred[k + 1];
    *xf = x_filt[k];
    *Pf = P_filt[k];
  }
};

/// A and Qd as per-epoch full matrices.
struct VectorSource : FilteredVectors {
  const std::vector<const ErrMat*>& A;
  const std::vector<const ErrMat*>& Qd;

  template <class Mat, class Vec>
  void Load(size_t k, Mat* Ak1, Mat* Qdk1, Vec* xpk1, Vec* xf, Mat* Pf) const {
    *Ak1 = *A[k + 1];
    *Qdk1 = *Qd[k + 1];
    LoadStates(k, xpk1, xf, Pf);
  }
};

/// The open-loop filter's: A and Qd packed in its LinearizedFlight.
struct FlightSource : FilteredVectors {
  const LinearizedFlight& lin;

  template <class Mat, class Vec>
  void Load(size_t k, Mat* Ak1, Mat* Qdk1, Vec* xpk1, Vec* xf, Mat* Pf) const {
    lin.LoadTransition(k + 1, Ak1->data(), Qdk1->data());
    LoadStates(k, xpk1, xf, Pf);
  }
};

struct HistorySource {
  const RtsHistory& h;

  template <class Mat, class Vec>
  void LoadLast(size_t K, Vec* xf, Mat* Pf) const {
    h.LoadFiltered(K - 1, xf->data(), Pf->data());
  }
  template <class Mat, class Vec>
  void Load(size_t k, Mat* Ak1, Mat* Qdk1, Vec* xpk1, Vec* xf, Mat* Pf) const {
    h.LoadTransition(k + 1, Ak1->data(), Qdk1->data(), xpk1->data());
    h.LoadFiltered(k, xf->data(), Pf->data());
  }
};

template <class Source, class Emit>
void Dispatch(int n, size_t K, const Source& src, Emit&& emit) {
  if (n == kNumBaseStates) {
    Backward<kNumBaseStates>(K, src, emit);
  } else if (n == kMaxStates) {
    Backward<kMaxStates>(K, src, emit);
  } else {
    throw std::logic_error("RtsBackwardPass: the error state has 8 or 10 states");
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
  const VectorSource src{{x_filt, P_filt, x_pred}, A, Qd};
  Dispatch(static_cast<int>(x_filt[0].size()), K, src,
           [&](size_t k, const auto& xs, const auto& Ps) {
             (*x_smooth)[k] = xs;
             (*P_smooth)[k] = Ps;
           });
}

void RtsBackwardPass(const std::vector<const ErrMat*>& A, const std::vector<const ErrMat*>& Qd,
                     const std::vector<ErrVec>& x_filt, const std::vector<ErrMat>& P_filt,
                     const std::vector<ErrVec>& x_pred, const RtsEpochFn& emit) {
  const size_t K = x_filt.size();
  if (K == 0) return;
  const VectorSource src{{x_filt, P_filt, x_pred}, A, Qd};
  ErrVec xs;
  ErrMat Ps;
  Dispatch(static_cast<int>(x_filt[0].size()), K, src,
           [&](size_t k, const auto& xs_fixed, const auto& Ps_fixed) {
             xs = xs_fixed;
             Ps = Ps_fixed;
             emit(k, xs, Ps);
           });
}

void RtsBackwardPass(const LinearizedFlight& lin, const std::vector<ErrVec>& x_filt,
                     const std::vector<ErrMat>& P_filt, const std::vector<ErrVec>& x_pred,
                     std::vector<ErrVec>* x_smooth, std::vector<ErrMat>* P_smooth) {
  const size_t K = x_filt.size();
  x_smooth->resize(K);
  P_smooth->resize(K);
  if (K == 0) return;
  if (lin.epochs.size() != K)
    throw std::logic_error("RtsBackwardPass: the flight and the filtered states differ in length");
  const FlightSource src{{x_filt, P_filt, x_pred}, lin};
  Dispatch(lin.num_states(), K, src, [&](size_t k, const auto& xs, const auto& Ps) {
    (*x_smooth)[k] = xs;
    (*P_smooth)[k] = Ps;
  });
}

void RtsBackwardPass(const LinearizedFlight& lin, const std::vector<ErrVec>& x_filt,
                     const std::vector<ErrMat>& P_filt, const std::vector<ErrVec>& x_pred,
                     const RtsEpochFn& emit) {
  const size_t K = x_filt.size();
  if (K == 0) return;
  if (lin.epochs.size() != K)
    throw std::logic_error("RtsBackwardPass: the flight and the filtered states differ in length");
  const FlightSource src{{x_filt, P_filt, x_pred}, lin};
  ErrVec xs;
  ErrMat Ps;
  Dispatch(lin.num_states(), K, src, [&](size_t k, const auto& xs_fixed, const auto& Ps_fixed) {
    xs = xs_fixed;
    Ps = Ps_fixed;
    emit(k, xs, Ps);
  });
}

void RtsBackwardPass(const RtsHistory& history, const RtsEpochFn& emit) {
  const size_t K = history.size();
  if (K == 0) return;
  ErrVec xs;
  ErrMat Ps;
  Dispatch(history.num_states(), K, HistorySource{history},
           [&](size_t k, const auto& xs_fixed, const auto& Ps_fixed) {
             xs = xs_fixed;
             Ps = Ps_fixed;
             emit(k, xs, Ps);
           });
}

}  // namespace driftlab
