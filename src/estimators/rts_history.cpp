#include "driftlab/estimators/rts_history.h"

#include <stdexcept>

namespace driftlab {
namespace {

/// Epochs per block: 4096 x 1216 bytes = 5 MB for 8 states.
constexpr size_t kEpochsPerBlock = 4096;

// Record layout: A (n x n, column-major), Qd upper triangle (column by column: Qd(0..j, j)),
// x_pred (n), x_filt (n), P_filt upper triangle.
void PackUpper(const ErrMat& M, int n, double* out) {
  for (int j = 0; j < n; ++j)
    for (int i = 0; i <= j; ++i) *out++ = M(i, j);
}

void UnpackSymmetric(const double* in, int n, double* M) {
  for (int j = 0; j < n; ++j)
    for (int i = 0; i <= j; ++i) {
      const double v = *in++;
      M[i + j * n] = v;
      M[j + i * n] = v;
    }
}

}  // namespace

RtsHistory::RtsHistory(int num_states) : n_(num_states) {
  if (n_ != kNumBaseStates && n_ != kMaxStates)
    throw std::logic_error("RtsHistory: the error state has 8 or 10 states");
  packed_ = static_cast<size_t>(n_) * (n_ + 1) / 2;
  stride_ = static_cast<size_t>(n_) * n_ + 2 * packed_ + 2 * static_cast<size_t>(n_);
}

void RtsHistory::Push(const ErrMat& A, const ErrMat& Qd, const ErrVec& x_pred, const ErrVec& x_filt,
                      const ErrMat& P_filt) {
  const int n = n_;
  if (A.rows() != n || A.cols() != n || Qd.rows() != n || Qd.cols() != n || x_pred.size() != n ||
      x_filt.size() != n || P_filt.rows() != n || P_filt.cols() != n)
    throw std::logic_error("RtsHistory::Push: a matrix or vector of the wrong size");
  if (size_ % kEpochsPerBlock == 0) {
    // Uninitialised: the pages of a block become resident only as epochs fill them.
    blocks_.emplace_back(new double[kEpochsPerBlock * stride_]);
  }
  double* r = blocks_.back().get() + (size_ % kEpochsPerBlock) * stride_;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) *r++ = A(i, j);
  PackUpper(Qd, n, r);
  r += packed_;
  for (int i = 0; i < n; ++i) *r++ = x_pred(i);
  for (int i = 0; i < n; ++i) *r++ = x_filt(i);
  PackUpper(P_filt, n, r);
  ++size_;
}

const double* RtsHistory::Record(size_t k) const {
  if (k >= size_) throw std::out_of_range("RtsHistory: epoch out of range");
  return blocks_[k / kEpochsPerBlock].get() + (k % kEpochsPerBlock) * stride_;
}

void RtsHistory::LoadTransition(size_t k, double* A, double* Qd, double* x_pred) const {
  const double* r = Record(k);
  const size_t nn = static_cast<size_t>(n_) * n_;
  for (size_t i = 0; i < nn; ++i) A[i] = r[i];
  r += nn;
  UnpackSymmetric(r, n_, Qd);
  r += packed_;
  for (int i = 0; i < n_; ++i) x_pred[i] = r[i];
}

void RtsHistory::LoadFiltered(size_t k, double* x_filt, double* P_filt) const {
  const double* r = Record(k) + static_cast<size_t>(n_) * n_ + packed_ + n_;
  for (int i = 0; i < n_; ++i) x_filt[i] = r[i];
  UnpackSymmetric(r + n_, n_, P_filt);
}

}  // namespace driftlab
