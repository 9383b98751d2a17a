#include "driftlab/ins/packed_matrices.h"

#include <stdexcept>

namespace driftlab {

void PackSquare(const ErrMat& M, int n, double* out) {
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) *out++ = M(i, j);
}

void PackUpper(const ErrMat& M, int n, double* out) {
  for (int j = 0; j < n; ++j)
    for (int i = 0; i <= j; ++i) *out++ = M(i, j);
}

void UnpackSquare(const double* in, int n, double* M) {
  const size_t nn = static_cast<size_t>(n) * n;
  for (size_t i = 0; i < nn; ++i) M[i] = in[i];
}

void UnpackSymmetric(const double* in, int n, double* M) {
  for (int j = 0; j < n; ++j)
    for (int i = 0; i <= j; ++i) {
      const double v = *in++;
      M[i + j * n] = v;
      M[j + i * n] = v;
    }
}

bool IsExactlySymmetric(const ErrMat& M) {
  if (M.rows() != M.cols()) return false;
  for (int j = 0; j < M.cols(); ++j)
    for (int i = 0; i < j; ++i)
      if (!(M(i, j) == M(j, i))) return false;
  return true;
}

PackedRecords::PackedRecords(size_t stride, size_t records_per_block)
    : stride_(stride), per_block_(records_per_block) {
  if (stride_ == 0 || per_block_ == 0)
    throw std::logic_error("PackedRecords: the stride and the block size must be positive");
}

double* PackedRecords::Append() {
  if (size_ % per_block_ == 0) {
    // Uninitialised: the pages of a block become resident only as records fill them.
    blocks_.emplace_back(new double[per_block_ * stride_]);
  }
  double* r = blocks_.back().get() + (size_ % per_block_) * stride_;
  ++size_;
  return r;
}

const double* PackedRecords::at(size_t k) const {
  if (k >= size_) throw std::out_of_range("PackedRecords: record out of range");
  return (*this)[k];
}

void PackedRecords::clear() {
  std::vector<std::unique_ptr<double[]>>().swap(blocks_);
  size_ = 0;
}

}  // namespace driftlab
