// The packing of per-epoch matrices at the state's size (ins/packed_matrices.h) and the
// linearised flight's packed transitions: every round trip gives back exactly what was packed
// (tolerance 0), across block boundaries, for 8 and 10 states; what would not survive packing
// (a Qd that is not exactly symmetric, a wrong size) is refused; and the RTS pass reading A and
// Qd from the packed flight equals the pass on full per-epoch matrices bit for bit.
#include "driftlab/ins/packed_matrices.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>

#include "driftlab/estimators/kalman_rts.h"
#include "driftlab/estimators/linear_kalman.h"
#include "driftlab/ins/linearized_flight.h"

namespace driftlab {
namespace {

Eigen::MatrixXd RandomMatrix(int r, int c, std::mt19937_64* rng) {
  std::normal_distribution<double> n01;
  Eigen::MatrixXd M(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) M(i, j) = n01(*rng);
  return M;
}

// Values no rounding could reproduce by chance: full-mantissa randoms over many decades,
// negative zero, a denormal and the extremes.
ErrMat Awkward(int n, std::mt19937_64* rng) {
  ErrMat M = ErrMat(RandomMatrix(n, n, rng));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) M(i, j) *= std::pow(10.0, (i * 7 + j * 3) % 40 - 20);
  M(0, n - 1) = -0.0;
  M(n - 1, 0) = std::numeric_limits<double>::denorm_min();
  M(1, 2) = std::numeric_limits<double>::max();
  M(2, 1) = -std::numeric_limits<double>::min();
  return M;
}

ErrMat Symmetric(const ErrMat& M) {
  ErrMat S = M;
  for (int j = 0; j < M.cols(); ++j)
    for (int i = 0; i < j; ++i) S(j, i) = S(i, j);
  return S;
}

// Bitwise equality (EXPECT_EQ on matrices would take -0.0 for 0.0).
bool SameBits(const ErrMat& a, const ErrMat& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  return std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

TEST(PackedMatrices, SquareAndUpperRoundTripExactly) {
  std::mt19937_64 rng(11);
  for (int n : {kNumBaseStates, kMaxStates}) {
    const ErrMat M = Awkward(n, &rng);
    const ErrMat S = Symmetric(M);
    std::vector<double> sq(n * n), up(PackedTriangleSize(n));
    PackSquare(M, n, sq.data());
    PackUpper(S, n, up.data());
    ErrMat M2(n, n), S2(n, n);
    UnpackSquare(sq.data(), n, M2.data());
    UnpackSymmetric(up.data(), n, S2.data());
    EXPECT_TRUE(SameBits(M, M2)) << "n " << n;
    EXPECT_TRUE(SameBits(S, S2)) << "n " << n;
    EXPECT_EQ(up.size(), static_cast<size_t>(n * (n + 1) / 2));
  }
}

TEST(PackedMatrices, ExactSymmetryIsTestedBitForBit) {
  std::mt19937_64 rng(12);
  ErrMat S = Symmetric(Awkward(8, &rng));
  EXPECT_TRUE(IsExactlySymmetric(S));
  S(3, 5) = std::nextafter(S(5, 3), 1e300);
  EXPECT_FALSE(IsExactlySymmetric(S));
  EXPECT_FALSE(IsExactlySymmetric(ErrMat::Zero(8, 10)));
}

TEST(PackedRecords, KeepsEveryRecordAcrossBlocks) {
  PackedRecords r(3, 4);  // 4 records a block: 10 records fill two and start a third
  for (int k = 0; k < 10; ++k) {
    double* p = r.Append();
    for (int i = 0; i < 3; ++i) p[i] = 10.0 * k + i;
  }
  ASSERT_EQ(r.size(), 10u);
  for (size_t k = 0; k < 10; ++k)
    for (int i = 0; i < 3; ++i) EXPECT_EQ(r.at(k)[i], 10.0 * k + i) << k;
  EXPECT_THROW(r.at(10), std::out_of_range);
  r.clear();
  EXPECT_TRUE(r.empty());
  EXPECT_THROW(r.at(0), std::out_of_range);
  EXPECT_THROW(PackedRecords(0), std::logic_error);
}

LinearizedFlight RandomFlight(int n, int K, std::mt19937_64* rng, std::vector<ErrMat>* A,
                              std::vector<ErrMat>* Qd) {
  LinearizedFlight lin;
  lin.model.accel_bias_states = (n == kMaxStates);
  for (int k = 0; k < K; ++k) {
    A->push_back(ErrMat(0.95 * Eigen::MatrixXd::Identity(n, n) + 0.01 * RandomMatrix(n, n, rng)));
    const Eigen::MatrixXd L = 0.05 * RandomMatrix(n, n, rng);
    Eigen::MatrixXd Q = L * L.transpose() + 1e-4 * Eigen::MatrixXd::Identity(n, n);
    Qd->push_back(ErrMat(0.5 * (Q + Q.transpose())));
    LinearizedEpoch e;
    e.t_ns = (k + 1) * 100000000LL;
    e.has_measurement = (k % 4 != 2);
    e.z = RandomMatrix(2, 1, rng);
    e.R = 0.05 * Eigen::Matrix2d::Identity();
    lin.Push(e, A->back(), Qd->back());
  }
  return lin;
}

TEST(LinearizedFlightPacking, TransitionsRoundTripExactlyAcrossBlocks) {
  std::mt19937_64 rng(13);
  for (int n : {kNumBaseStates, kMaxStates}) {
    std::vector<ErrMat> A, Qd;
    const int K = 9000;  // more than two blocks of 4096 epochs
    LinearizedFlight lin = RandomFlight(n, K, &rng, &A, &Qd);
    // Awkward values too, at a block boundary.
    A[4096] = Awkward(n, &rng);
    Qd[4096] = Symmetric(Awkward(n, &rng));
    LinearizedFlight lin2;
    lin2.model = lin.model;
    for (int k = 0; k < K; ++k) lin2.Push(lin.epochs[k], A[k], Qd[k]);
    ASSERT_EQ(lin2.epochs.size(), static_cast<size_t>(K));
    ErrMat Ak, Qk;
    for (int k = 0; k < K; ++k) {
      lin2.Transition(k, &Ak, &Qk);
      ASSERT_TRUE(SameBits(Ak, A[k])) << "n " << n << " epoch " << k;
      ASSERT_TRUE(SameBits(Qk, Qd[k])) << "n " << n << " epoch " << k;
      ASSERT_TRUE(SameBits(lin2.A(k), A[k])) << "n " << n << " epoch " << k;
      ASSERT_TRUE(SameBits(lin2.Qd(k), Qd[k])) << "n " << n << " epoch " << k;
    }
    EXPECT_THROW(lin2.A(K), std::out_of_range);
    lin2.Release();
    EXPECT_TRUE(lin2.epochs.empty());
    EXPECT_THROW(lin2.A(0), std::out_of_range);
  }
}

TEST(LinearizedFlightPacking, RefusesWhatPackingWouldChange) {
  LinearizedFlight lin;  // 8 states
  const ErrMat I8 = ErrMat::Identity(8, 8);
  ErrMat Q = I8;
  Q(0, 1) = 1e-9;  // Q(1, 0) stays 0: the upper triangle alone would not give it back
  EXPECT_THROW(lin.Push(LinearizedEpoch{}, I8, Q), std::logic_error);
  EXPECT_THROW(lin.Push(LinearizedEpoch{}, ErrMat::Identity(10, 10), I8), std::logic_error);
  EXPECT_THROW(lin.Push(LinearizedEpoch{}, I8, ErrMat::Identity(10, 10)), std::logic_error);
  EXPECT_TRUE(lin.epochs.empty());
  lin.Push(LinearizedEpoch{}, I8, I8);
  lin.epochs.push_back(LinearizedEpoch{});  // an epoch without its transition
  EXPECT_THROW(lin.Push(LinearizedEpoch{}, I8, I8), std::logic_error);
  EXPECT_THROW(lin.A(1), std::out_of_range);
}

TEST(LinearizedFlightPacking, RtsPassOnThePackedFlightEqualsThePassOnFullMatrices) {
  std::mt19937_64 rng(14);
  for (int n : {kNumBaseStates, kMaxStates}) {
    std::vector<ErrMat> A, Qd;
    const LinearizedFlight lin = RandomFlight(n, 5000, &rng, &A, &Qd);
    LinearKalmanOptions o;
    o.smooth = false;
    const LinearKalmanResult f = RunLinearKalman(lin, ErrVec::Zero(n), ErrMat::Identity(n, n), o);
    // The predictions the filter made (x_p_k = A_k x_f_k-1).
    std::vector<ErrVec> x_pred(f.x_filt.size());
    x_pred[0] = ErrVec::Zero(n);
    for (size_t k = 1; k < f.x_filt.size(); ++k) x_pred[k] = A[k] * f.x_filt[k - 1];
    std::vector<const ErrMat*> pA, pQ;
    for (size_t k = 0; k < A.size(); ++k) {
      pA.push_back(&A[k]);
      pQ.push_back(&Qd[k]);
    }
    std::vector<ErrVec> xs_full, xs_lin;
    std::vector<ErrMat> Ps_full, Ps_lin;
    RtsBackwardPass(pA, pQ, f.x_filt, f.P_filt, x_pred, &xs_full, &Ps_full);
    RtsBackwardPass(lin, f.x_filt, f.P_filt, x_pred, &xs_lin, &Ps_lin);
    ASSERT_EQ(xs_lin.size(), xs_full.size());
    size_t calls = 0;
    RtsBackwardPass(lin, f.x_filt, f.P_filt, x_pred,
                    [&](size_t k, const ErrVec& x, const ErrMat& P) {
                      EXPECT_TRUE(x == xs_full[k] && P == Ps_full[k]) << "emit, epoch " << k;
                      ++calls;
                    });
    EXPECT_EQ(calls, xs_full.size());
    for (size_t k = 0; k < xs_full.size(); ++k) {
      ASSERT_TRUE(xs_lin[k] == xs_full[k]) << "n " << n << " epoch " << k;
      ASSERT_TRUE(SameBits(Ps_lin[k], Ps_full[k])) << "n " << n << " epoch " << k;
    }
    // A flight and states of different lengths are refused.
    std::vector<ErrVec> x_check(1, ErrVec::Zero(n));
    EXPECT_THROW(RtsBackwardPass(lin, x_check, std::vector<ErrMat>(1, ErrMat::Identity(n, n)),
                                 x_check, &xs_lin, &Ps_lin),
                 std::logic_error);
  }
}

}  // namespace
}  // namespace driftlab
