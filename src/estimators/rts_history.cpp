#include "driftlab/estimators/rts_history.h"

#include <stdexcept>

namespace driftlab {
namespace {

/// Epochs per block: 4096 x 1216 bytes = 5 MB for 8 states.
constexpr size_t kEpochsPerBlock = 4096;

// Record layout: A (n x n, column-major), Qd upper triangle (column by column: Qd(0..j, j)),
// x_pred (n), x_filt (n), P_filt upper triangle.
int CheckedStates(int n) {
  if (n != kNumBaseStates && n != kMaxStates)
    throw std::logic_error("RtsHistory: the error state has 8 or 10 states");
  return n;
}

size_t Stride(int n) { return static_cast<size_t>(n) * n + 2 * PackedTriangleSize(n) + 2 * n; }

}  // namespace

RtsHistory::RtsHistory(int num_states)
    : n_(CheckedStates(num_states)),
      packed_(PackedTriangleSize(n_)),
      records_(Stride(n_), kEpochsPerBlock) {}

void RtsHistory::Push(const ErrMat& A, const ErrMat& Qd, const ErrVec& x_pred, const ErrVec& x_filt,
                      const ErrMat& P_filt) {
  const int n = n_;
  if (A.rows() != n || A.cols() != n || Qd.rows() != n || Qd.cols() != n || x_pred.size() != n ||
      x_filt.size() != n || P_filt.rows() != n || P_filt.cols() != n)
    throw std::logic_error("RtsHistory::Push: a matrix or vector of the wrong size");
  double* r = records_.Append();
  PackSquare(A, n, r);
  r += static_cast<size_t>(n) * n;
  PackUpper(Qd, n, r);
  r += packed_;
  for (int i = 0; i < n; ++i) *r++ = x_pred(i);
  for (int i = 0; i < n; ++i) *r++ = x_filt(i);
  PackUpper(P_filt, n, r);
}

void RtsHistory::LoadTransition(size_t k, double* A, double* Qd, double* x_pred) const {
  const double* r = records_.at(k);
  const size_t nn = static_cast<size_t>(n_) * n_;
  UnpackSquare(r, n_, A);
  r += nn;
  UnpackSymmetric(r, n_, Qd);
  r += packed_;
  for (int i = 0; i < n_; ++i) x_pred[i] = r[i];
}

void RtsHistory::LoadFiltered(size_t k, double* x_filt, double* P_filt) const {
  const double* r = records_.at(k) + static_cast<size_t>(n_) * n_ + packed_ + n_;
  for (int i = 0; i < n_; ++i) x_filt[i] = r[i];
  UnpackSymmetric(r + n_, n_, P_filt);
}

}  // namespace driftlab
