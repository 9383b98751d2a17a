// The Rauch-Tung-Striebel backward pass shared by the open-loop filter (RunLinearKalman) and the
// closed-loop filter (whose resets are known inputs of the same linear system).
//
// System: x_k = A_k (x_{k-1} - u_{k-1}) + w_k, w_k ~ N(0, Qd_k), with u_{k-1} a known input (the
// closed-loop reset; zero in open loop). Given the filtered x_f_k, P_f_k and the one-step
// predictions x_p_{k+1} = A_{k+1} (x_f_k - u_k), P_p_{k+1} = A_{k+1} P_f_k A_{k+1}^T + Qd_{k+1}:
//   G_k   = P_f_k A_{k+1}^T P_p_{k+1}^{-1}
//   x_s_k = x_f_k + G_k (x_s_{k+1} - x_p_{k+1})
//   P_s_k = P_f_k + G_k (P_s_{k+1} - P_p_{k+1}) G_k^T
// starting from x_s_N = x_f_N, P_s_N = P_f_N. Exact (no tuning); P_p is factorised by Cholesky
// (LDLT if it is only semi-definite). The state has 8 or 10 states (std::logic_error otherwise).
#pragma once

#include <functional>
#include <vector>

#include "driftlab/estimators/rts_history.h"
#include "driftlab/ins/error_model.h"
#include "driftlab/ins/linearized_flight.h"

namespace driftlab {

/// A[k], Qd[k]: transition into epoch k (A[0] unused). x_pred[k]: prediction for epoch k
/// (x_pred[0] unused). Writes x_smooth, P_smooth (resized to the number of epochs).
void RtsBackwardPass(const std::vector<const ErrMat*>& A, const std::vector<const ErrMat*>& Qd,
                     const std::vector<ErrVec>& x_filt, const std::vector<ErrMat>& P_filt,
                     const std::vector<ErrVec>& x_pred, std::vector<ErrVec>* x_smooth,
                     std::vector<ErrMat>* P_smooth);

/// The smoothed state of epoch k, handed over as the pass reaches it.
using RtsEpochFn = std::function<void(size_t k, const ErrVec& x_smooth, const ErrMat& P_smooth)>;

/// The same pass on the same vectors, handing each smoothed epoch to emit (last first) instead
/// of keeping it; bit for bit the pass above.
void RtsBackwardPass(const std::vector<const ErrMat*>& A, const std::vector<const ErrMat*>& Qd,
                     const std::vector<ErrVec>& x_filt, const std::vector<ErrMat>& P_filt,
                     const std::vector<ErrVec>& x_pred, const RtsEpochFn& emit);

/// The same passes with A and Qd read from a linearised flight (its packed transitions, epoch k
/// of lin for entry k of the vectors); bit for bit the passes above on the same matrices.
void RtsBackwardPass(const LinearizedFlight& lin, const std::vector<ErrVec>& x_filt,
                     const std::vector<ErrMat>& P_filt, const std::vector<ErrVec>& x_pred,
                     std::vector<ErrVec>* x_smooth, std::vector<ErrMat>* P_smooth);
void RtsBackwardPass(const LinearizedFlight& lin, const std::vector<ErrVec>& x_filt,
                     const std::vector<ErrMat>& P_filt, const std::vector<ErrVec>& x_pred,
                     const RtsEpochFn& emit);

/// The same pass over a compact history (estimators/rts_history.h): calls emit once per epoch,
/// from the last (x_s = x_f, P_s = P_f) down to epoch 0, so a caller keeps only what it needs
/// of the smoothed states. Equal to the pass above on the same epochs, bit for bit.
void RtsBackwardPass(const RtsHistory& history, const RtsEpochFn& emit);

}  // namespace driftlab
