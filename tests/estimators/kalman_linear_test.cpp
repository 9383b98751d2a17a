// RunLinearKalman: analytic cases and an exact cross-check of the RTS pass against the dense
// batch least-squares solution of the same linear-Gaussian problem.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "driftlab/estimators/linear_kalman.h"

namespace driftlab {
namespace {

// Constant state observed directly: the posterior of dVE after N measurements of variance r is
// 1 / (1/p0 + N/r), and the estimate is the precision-weighted mean.
TEST(LinearKalman, ConstantStateMatchesThePrecisionWeightedMean) {
  LinearizedFlight lin;
  const int n = lin.num_states();
  const double p0 = 4.0, r = 0.25;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n01;
  double sum_z = 0.0;
  const int N = 50;
  for (int k = 0; k < N; ++k) {
    LinearizedEpoch e;
    e.t_ns = (k + 1) * 100000000LL;
    e.has_measurement = true;
    e.z = Eigen::Vector2d(1.0 + std::sqrt(r) * n01(rng), -2.0 + std::sqrt(r) * n01(rng));
    e.R = Eigen::Matrix2d::Identity() * r;
    sum_z += e.z.x();
    lin.Push(e, ErrMat::Identity(n, n), ErrMat::Zero(n, n));
  }
  const ErrVec x0 = ErrVec::Zero(n);
  const ErrMat P0 = ErrMat::Identity(n, n) * p0;
  const LinearKalmanResult res = RunLinearKalman(lin, x0, P0, {});
  const double var = 1.0 / (1.0 / p0 + N / r);
  EXPECT_NEAR(res.P_filt.back()(kDVE, kDVE), var, 1e-12);
  EXPECT_NEAR(res.x_filt.back()(kDVE), var * (sum_z / r), 1e-12);
  // Unobserved states keep their prior.
  EXPECT_NEAR(res.P_filt.back()(kDriftZ, kDriftZ), p0, 1e-12);
  // A constant: every smoothed epoch equals the final filtered one.
  for (size_t k = 0; k < lin.epochs.size(); ++k) {
    EXPECT_NEAR(res.x_smooth[k](kDVE), res.x_filt.back()(kDVE), 1e-12);
    EXPECT_NEAR(res.P_smooth[k](kDVE, kDVE), var, 1e-12);
  }
  EXPECT_EQ(res.updates, N);
  EXPECT_EQ(res.rejected, 0);
  ASSERT_EQ(res.innovations.size(), static_cast<size_t>(N));
}

// Random stable system with full-rank Qd: the RTS means and covariances equal the dense
// information-form batch solution over [x_prior, x_0 .. x_{N-1}].
TEST(LinearKalman, RtsEqualsTheDenseBatchSolution) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n01;
  auto randm = [&](int r, int c) {
    Eigen::MatrixXd M(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) M(i, j) = n01(rng);
    return M;
  };
  for (int n : {8, 10}) {
    LinearizedFlight lin;
    lin.model.accel_bias_states = (n == 10);
    ASSERT_EQ(lin.num_states(), n);
    const int N = 25;
    for (int k = 0; k < N; ++k) {
      LinearizedEpoch e;
      e.t_ns = (k + 1) * 100000000LL;
      const ErrMat A = ErrMat::Identity(n, n) + 0.1 * ErrMat(randm(n, n));
      const Eigen::MatrixXd L = 0.1 * randm(n, n);
      const Eigen::MatrixXd Q = L * L.transpose() + 1e-3 * Eigen::MatrixXd::Identity(n, n);
      const ErrMat Qd = 0.5 * (Q + Q.transpose());  // exactly symmetric, as Linearize makes it
      e.has_measurement = (k % 4 != 2);             // some prediction-only epochs
      e.z = Eigen::Vector2d(n01(rng), n01(rng));
      const Eigen::Matrix2d Lr = 0.3 * Eigen::Matrix2d(randm(2, 2));
      e.R = Lr * Lr.transpose() + 0.05 * Eigen::Matrix2d::Identity();
      lin.Push(e, A, Qd);
    }
    const ErrVec x0 = ErrVec(0.5 * randm(n, 1));
    const Eigen::MatrixXd Lp = randm(n, n);
    const ErrMat P0 = ErrMat(Lp * Lp.transpose() + Eigen::MatrixXd::Identity(n, n));
    const LinearKalmanResult res = RunLinearKalman(lin, x0, P0, {});

    // Dense normal equations.
    const int M = n * (N + 1);
    Eigen::MatrixXd Lam = Eigen::MatrixXd::Zero(M, M);
    Eigen::VectorXd eta = Eigen::VectorXd::Zero(M);
    const Eigen::MatrixXd P0i = Eigen::MatrixXd(P0).inverse();
    Lam.block(0, 0, n, n) += P0i;
    eta.segment(0, n) += P0i * Eigen::VectorXd(x0);
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(2, n);
    H(0, kDVE) = H(1, kDVN) = 1.0;
    for (int k = 0; k < N; ++k) {
      const LinearizedEpoch& e = lin.epochs[k];
      const Eigen::MatrixXd Qi = Eigen::MatrixXd(lin.Qd(k)).inverse();
      Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, M);  // x_k - A x_{k-1}
      J.block(0, n * k, n, n) = -Eigen::MatrixXd(lin.A(k));
      J.block(0, n * (k + 1), n, n) = Eigen::MatrixXd::Identity(n, n);
      Lam += J.transpose() * Qi * J;
      if (e.has_measurement) {
        const Eigen::Matrix2d Ri = e.R.inverse();
        Lam.block(n * (k + 1), n * (k + 1), n, n) += H.transpose() * Ri * H;
        eta.segment(n * (k + 1), n) += H.transpose() * Ri * e.z;
      }
    }
    const Eigen::VectorXd xb = Lam.ldlt().solve(eta);
    const Eigen::MatrixXd Pb = Lam.inverse();
    double max_dx = 0.0, max_dP = 0.0;
    for (int k = 0; k < N; ++k) {
      max_dx = std::max(
          max_dx,
          (Eigen::VectorXd(res.x_smooth[k]) - xb.segment(n * (k + 1), n)).cwiseAbs().maxCoeff());
      max_dP = std::max(
          max_dP, (Eigen::MatrixXd(res.P_smooth[k]) - Pb.block(n * (k + 1), n * (k + 1), n, n))
                      .cwiseAbs()
                      .maxCoeff());
    }
    EXPECT_LT(max_dx, 1e-9) << "n = " << n;
    EXPECT_LT(max_dP, 1e-9) << "n = " << n;
    // The last filtered epoch is the batch solution too.
    EXPECT_LT((Eigen::VectorXd(res.x_filt.back()) - xb.tail(n)).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_EQ(res.updates + res.rejected, static_cast<long>(res.innovations.size()));
  }
}

// An outlier beyond the chi-square gate is rejected and counted; without the gate it is used.
TEST(LinearKalman, GateRejectsAnOutlier) {
  LinearizedFlight lin;
  const int n = lin.num_states();
  for (int k = 0; k < 20; ++k) {
    LinearizedEpoch e;
    e.t_ns = (k + 1) * 100000000LL;
    e.has_measurement = true;
    e.z = Eigen::Vector2d(0.01 * (k % 3 - 1), 0.0);
    if (k == 12) e.z = Eigen::Vector2d(5.0, -5.0);
    e.R = Eigen::Matrix2d::Identity() * 0.01;
    lin.Push(e, ErrMat::Identity(n, n), ErrMat::Identity(n, n) * 1e-6);
  }
  LinearKalmanOptions o;
  o.gate_chi2 = 13.8;
  const LinearKalmanResult gated =
      RunLinearKalman(lin, ErrVec::Zero(n), ErrMat::Identity(n, n) * 0.01, o);
  EXPECT_EQ(gated.rejected, 1);
  EXPECT_EQ(gated.updates, 19);
  EXPECT_FALSE(gated.innovations[12].used);
  EXPECT_GT(gated.innovations[12].nis, 1000.0);
  EXPECT_LT(std::abs(gated.x_filt.back()(kDVE)), 0.01);
  o.gate_chi2 = std::numeric_limits<double>::infinity();
  const LinearKalmanResult open =
      RunLinearKalman(lin, ErrVec::Zero(n), ErrMat::Identity(n, n) * 0.01, o);
  EXPECT_EQ(open.rejected, 0);
  EXPECT_GT(std::abs(open.x_filt.back()(kDVE)), 0.1);
}

}  // namespace
}  // namespace driftlab
