// What the RTS backward pass (estimators/kalman_rts.h) needs of each epoch of a forward filter
// run, stored compactly: per epoch the transition A_k (n x n), the process noise Qd_k and the
// filtered covariance P_f_k as their upper triangles (both are exactly symmetric: the filter and
// the propagator symmetrise them), the prediction x_p_k and the filtered x_f_k. Nothing is
// rounded: unpacking gives back the very doubles that were pushed (for symmetric Qd and P), so
// the backward pass on this store equals the one on full per-epoch matrices bit for bit.
//
// Size per epoch, n = 8: (64 + 2 x 36 + 2 x 8) doubles = 1216 bytes (n = 10: 1840 bytes), where
// full bounded-dynamic ErrMat / ErrVec copies of the same (A, Qd, P_f, x_p, x_f) take 2624 bytes
// whatever n. The records live in fixed-size blocks (ins/packed_matrices.h, the packing shared
// with the linearised flight), so the store grows without reallocating (no transient second
// copy) and holds at most one partly filled block beyond its content.
#pragma once

#include <cstddef>

#include "driftlab/ins/error_model.h"
#include "driftlab/ins/packed_matrices.h"

namespace driftlab {

class RtsHistory {
 public:
  /// num_states: 8 or 10 (std::logic_error otherwise).
  explicit RtsHistory(int num_states);

  /// Epoch k = size(): A, Qd the transition into it (unused for k = 0), x_pred the prediction
  /// for it (unused for k = 0), x_filt, P_filt its filtered state. Qd and P_filt must be
  /// symmetric (their upper triangles are kept).
  void Push(const ErrMat& A, const ErrMat& Qd, const ErrVec& x_pred, const ErrVec& x_filt,
            const ErrMat& P_filt);

  size_t size() const { return records_.size(); }
  bool empty() const { return records_.empty(); }
  int num_states() const { return n_; }
  /// Doubles per epoch.
  size_t stride() const { return records_.stride(); }

  /// Unpack epoch k into column-major n x n arrays (A, Qd) and n-vectors (x_pred).
  void LoadTransition(size_t k, double* A, double* Qd, double* x_pred) const;
  /// Unpack epoch k's filtered state: x_filt (n), P_filt (column-major n x n).
  void LoadFiltered(size_t k, double* x_filt, double* P_filt) const;

 private:
  int n_;
  size_t packed_;  ///< n (n + 1) / 2
  PackedRecords records_;
};

}  // namespace driftlab
