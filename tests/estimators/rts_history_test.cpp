// RtsHistory (the compact per-epoch store of the RTS pass) and the backward pass over it: the
// store gives back exactly what was pushed, and the pass on it equals the pass on full
// per-epoch matrices bit for bit (tolerance 0), over more epochs than one block holds.
#include "driftlab/estimators/rts_history.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <stdexcept>

#include "driftlab/estimators/kalman_rts.h"

namespace driftlab {
namespace {

struct RandomRun {
  std::vector<ErrMat> A, Qd, P_filt;
  std::vector<ErrVec> x_pred, x_filt;
};

// A forward Kalman filter on a random stable system with a measurement of dVE, dVN at most
// epochs: the filtered covariances are those of a real run (symmetrised, as the filters do).
RandomRun MakeRun(int n, int K, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01;
  auto randm = [&](int r, int c) {
    Eigen::MatrixXd M(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) M(i, j) = n01(rng);
    return M;
  };
  RandomRun run;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(2, n);
  H(0, kDVE) = H(1, kDVN) = 1.0;
  const Eigen::Matrix2d R = 0.05 * Eigen::Matrix2d::Identity();
  Eigen::VectorXd x = 0.5 * randm(n, 1);
  Eigen::MatrixXd P = Eigen::MatrixXd::Identity(n, n);
  for (int k = 0; k < K; ++k) {
    // Near the identity, as a discretised error model is, and stable (spectral radius about
    // 0.95 + 0.01 sqrt(n) < 1), so that nothing overflows over the epochs.
    const Eigen::MatrixXd A = 0.95 * Eigen::MatrixXd::Identity(n, n) + 0.01 * randm(n, n);
    const Eigen::MatrixXd L = 0.05 * randm(n, n);
    Eigen::MatrixXd Qd = L * L.transpose() + 1e-4 * Eigen::MatrixXd::Identity(n, n);
    Qd = 0.5 * (Qd + Qd.transpose()).eval();
    if (k > 0) {
      x = A * x;
      P = A * P * A.transpose() + Qd;
      P = 0.5 * (P + P.transpose()).eval();
    }
    run.A.push_back(ErrMat(A));
    run.Qd.push_back(ErrMat(Qd));
    run.x_pred.push_back(ErrVec(x));
    if (k % 5 != 3) {
      const Eigen::Vector2d z(n01(rng), n01(rng));
      const Eigen::MatrixXd S = H * P * H.transpose() + R;
      const Eigen::MatrixXd Kg = P * H.transpose() * S.inverse();
      x += Kg * (z - H * x);
      const Eigen::MatrixXd IKH = Eigen::MatrixXd::Identity(n, n) - Kg * H;
      P = IKH * P * IKH.transpose() + Kg * R * Kg.transpose();
      P = 0.5 * (P + P.transpose()).eval();
    }
    run.x_filt.push_back(ErrVec(x));
    run.P_filt.push_back(ErrMat(P));
  }
  return run;
}

RtsHistory Store(const RandomRun& run, int n) {
  RtsHistory h(n);
  for (size_t k = 0; k < run.A.size(); ++k)
    h.Push(run.A[k], run.Qd[k], run.x_pred[k], run.x_filt[k], run.P_filt[k]);
  return h;
}

// 9000 epochs: two full blocks of 4096 and a partial one.
constexpr int kEpochs = 9000;

TEST(RtsHistory, UnpacksExactlyWhatWasPushed) {
  for (int n : {kNumBaseStates, kMaxStates}) {
    const RandomRun run = MakeRun(n, kEpochs, 5);
    const RtsHistory h = Store(run, n);
    ASSERT_EQ(h.size(), static_cast<size_t>(kEpochs));
    EXPECT_EQ(h.stride(), static_cast<size_t>(n * n + n * (n + 1) + 2 * n));
    for (size_t k : {size_t{0}, size_t{1}, size_t{4095}, size_t{4096}, size_t{8191}, size_t{8192},
                     size_t{kEpochs - 1}}) {
      Eigen::MatrixXd A(n, n), Qd(n, n), P(n, n);
      Eigen::VectorXd xp(n), xf(n);
      h.LoadTransition(k, A.data(), Qd.data(), xp.data());
      h.LoadFiltered(k, xf.data(), P.data());
      EXPECT_EQ(A, Eigen::MatrixXd(run.A[k])) << "n " << n << " epoch " << k;
      EXPECT_EQ(Qd, Eigen::MatrixXd(run.Qd[k])) << "n " << n << " epoch " << k;
      EXPECT_EQ(xp, Eigen::VectorXd(run.x_pred[k])) << "n " << n << " epoch " << k;
      EXPECT_EQ(xf, Eigen::VectorXd(run.x_filt[k])) << "n " << n << " epoch " << k;
      EXPECT_EQ(P, Eigen::MatrixXd(run.P_filt[k])) << "n " << n << " epoch " << k;
    }
  }
}

TEST(RtsHistory, BackwardPassEqualsThePassOnFullMatricesBitForBit) {
  for (int n : {kNumBaseStates, kMaxStates}) {
    const RandomRun run = MakeRun(n, kEpochs, 7);
    std::vector<const ErrMat*> A, Qd;
    for (int k = 0; k < kEpochs; ++k) {
      A.push_back(&run.A[k]);
      Qd.push_back(&run.Qd[k]);
    }
    std::vector<ErrVec> xs_full;
    std::vector<ErrMat> Ps_full;
    RtsBackwardPass(A, Qd, run.x_filt, run.P_filt, run.x_pred, &xs_full, &Ps_full);
    ASSERT_EQ(xs_full.size(), static_cast<size_t>(kEpochs));

    const RtsHistory h = Store(run, n);
    std::vector<ErrVec> xs(kEpochs);
    std::vector<ErrMat> Ps(kEpochs);
    std::vector<size_t> order;
    RtsBackwardPass(h, [&](size_t k, const ErrVec& x, const ErrMat& P) {
      order.push_back(k);
      xs[k] = x;
      Ps[k] = P;
    });
    ASSERT_EQ(order.size(), static_cast<size_t>(kEpochs));
    for (size_t i = 0; i < order.size(); ++i) ASSERT_EQ(order[i], kEpochs - 1 - i);
    // The smoother did work: the first epoch moved away from its filtered state.
    EXPECT_GT((xs_full[0] - run.x_filt[0]).cwiseAbs().maxCoeff(), 1e-3) << "n " << n;
    long differ = 0;
    for (int k = 0; k < kEpochs; ++k)
      if (xs[k] != xs_full[k] || Ps[k] != Ps_full[k]) ++differ;
    EXPECT_EQ(differ, 0) << "n " << n << ": epochs where the compact pass differs";
    // The last epoch is the filtered one.
    EXPECT_EQ(xs.back(), run.x_filt.back());
    EXPECT_EQ(Ps.back(), run.P_filt.back());
  }
}

TEST(RtsHistory, RejectsAStateSizeTheModelDoesNotHave) {
  EXPECT_THROW(RtsHistory(9), std::logic_error);
  RtsHistory h(kNumBaseStates);
  const ErrMat M10 = ErrMat::Identity(kMaxStates, kMaxStates);
  const ErrMat M8 = ErrMat::Identity(kNumBaseStates, kNumBaseStates);
  const ErrVec v8 = ErrVec::Zero(kNumBaseStates);
  EXPECT_THROW(h.Push(M10, M8, v8, v8, M8), std::logic_error);
  EXPECT_TRUE(h.empty());
  int calls = 0;
  RtsBackwardPass(h, [&](size_t, const ErrVec&, const ErrMat&) { ++calls; });
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace driftlab
