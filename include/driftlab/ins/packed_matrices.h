// Per-epoch matrices stored at the state's actual size: the packing shared by the linearised
// flight (ins/linearized_flight.h: A_k and Qd_k of every epoch) and the RTS history
// (estimators/rts_history.h). A square n x n matrix is kept column by column, a symmetric one as
// its upper triangle (column by column: M(0..j, j)), n (n + 1) / 2 doubles. Nothing is rounded:
// unpacking gives back the very doubles that were packed (for a symmetric matrix).
//
// PackedRecords holds fixed-length records of doubles in fixed-size blocks, so it grows without
// reallocating (no transient second copy) and holds at most one partly filled block beyond its
// content; a block's pages become resident only as records fill them.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "driftlab/ins/error_model.h"

namespace driftlab {

/// Doubles of the upper triangle of an n x n matrix.
constexpr size_t PackedTriangleSize(int n) { return static_cast<size_t>(n) * (n + 1) / 2; }

/// M (n x n) column by column into out[0 .. n^2).
void PackSquare(const ErrMat& M, int n, double* out);
/// The upper triangle of M (n x n) into out[0 .. n (n + 1) / 2).
void PackUpper(const ErrMat& M, int n, double* out);
/// in (n^2 doubles, column-major) into the column-major n x n array M.
void UnpackSquare(const double* in, int n, double* M);
/// An upper triangle packed by PackUpper into the full symmetric column-major n x n array M.
void UnpackSymmetric(const double* in, int n, double* M);
/// Whether M is exactly symmetric (what PackUpper needs to be lossless).
bool IsExactlySymmetric(const ErrMat& M);

class PackedRecords {
 public:
  /// stride: doubles per record (> 0); records_per_block: records in one allocation (> 0).
  explicit PackedRecords(size_t stride, size_t records_per_block = 4096);

  /// A new record at the end, uninitialised: the caller writes its stride() doubles.
  double* Append();
  const double* operator[](size_t k) const {
    return blocks_[k / per_block_].get() + (k % per_block_) * stride_;
  }
  /// Record k, std::out_of_range past the end.
  const double* at(size_t k) const;

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  size_t stride() const { return stride_; }
  /// Frees every block.
  void clear();

 private:
  size_t stride_;
  size_t per_block_;
  size_t size_ = 0;
  std::vector<std::unique_ptr<double[]>> blocks_;
};

}  // namespace driftlab
