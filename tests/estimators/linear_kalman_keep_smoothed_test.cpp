// RunLinearKalman with keep_smoothed = false (the open-loop estimator's setting on long
// flights): the smoothed states it hands to on_smoothed are those of the default run, which
// keeps them all, bit for bit (tolerance 0); and it keeps none.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "driftlab/estimators/linear_kalman.h"

namespace driftlab {
namespace {

LinearizedFlight RandomFlight(int n, int N, std::mt19937_64* rng) {
  std::normal_distribution<double> n01;
  auto randm = [&](int r, int c) {
    Eigen::MatrixXd M(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) M(i, j) = n01(*rng);
    return M;
  };
  LinearizedFlight lin;
  lin.model.accel_bias_states = (n == kMaxStates);
  for (int k = 0; k < N; ++k) {
    LinearizedEpoch e;
    e.t_ns = (k + 1) * 100000000LL;
    const ErrMat A = ErrMat(0.95 * Eigen::MatrixXd::Identity(n, n) + 0.01 * randm(n, n));
    const Eigen::MatrixXd L = 0.05 * randm(n, n);
    const Eigen::MatrixXd Q = L * L.transpose() + 1e-4 * Eigen::MatrixXd::Identity(n, n);
    const ErrMat Qd =
        ErrMat(0.5 * (Q + Q.transpose()));  // exactly symmetric, as Linearize makes it
    e.has_measurement = (k % 4 != 2);       // some prediction-only epochs
    e.z = Eigen::Vector2d(n01(*rng), n01(*rng));
    e.R = 0.05 * Eigen::Matrix2d::Identity();
    lin.Push(e, A, Qd);
  }
  return lin;
}

TEST(LinearKalmanKeepSmoothed, HandsOverTheSmoothedStatesOfTheFullRunBitForBit) {
  std::mt19937_64 rng(23);
  for (int n : {kNumBaseStates, kMaxStates}) {
    const int N = 2000;
    const LinearizedFlight lin = RandomFlight(n, N, &rng);
    ASSERT_EQ(lin.num_states(), n);
    const ErrVec x0 = ErrVec::Constant(n, 0.3);
    const ErrMat P0 = ErrMat::Identity(n, n);
    const LinearKalmanResult full = RunLinearKalman(lin, x0, P0, {});
    ASSERT_EQ(full.x_smooth.size(), static_cast<size_t>(N));

    LinearKalmanOptions o;
    o.keep_smoothed = false;
    std::vector<ErrVec> xs(N);
    std::vector<ErrMat> Ps(N);
    std::vector<int> calls(N, 0);
    size_t expected_next = N - 1;
    bool in_order = true;
    o.on_smoothed = [&](size_t k, const ErrVec& x, const ErrMat& P) {
      in_order = in_order && k == expected_next;
      --expected_next;
      ++calls[k];
      xs[k] = x;
      Ps[k] = P;
    };
    const LinearKalmanResult lean = RunLinearKalman(lin, x0, P0, o);
    EXPECT_TRUE(lean.x_smooth.empty());
    EXPECT_TRUE(lean.P_smooth.empty());
    EXPECT_TRUE(in_order) << "n " << n << ": epochs are handed over last to first";
    long differ = 0, missed = 0;
    for (int k = 0; k < N; ++k) {
      missed += calls[k] != 1;
      if (xs[k] != full.x_smooth[k] || Ps[k] != full.P_smooth[k]) ++differ;
    }
    EXPECT_EQ(missed, 0) << "n " << n;
    EXPECT_EQ(differ, 0) << "n " << n << ": epochs where the handed-over state differs";
    // The smoother did work, and the filtered states are the same.
    EXPECT_GT((full.x_smooth[0] - full.x_filt[0]).cwiseAbs().maxCoeff(), 1e-3) << "n " << n;
    EXPECT_EQ(lean.x_filt.back(), full.x_filt.back());
    EXPECT_EQ(lean.P_filt.back(), full.P_filt.back());

    // With keep_smoothed (the default) the callback sees the kept states.
    LinearKalmanOptions both;
    long seen = 0;
    both.on_smoothed = [&](size_t k, const ErrVec& x, const ErrMat&) {
      seen += x == full.x_smooth[k];
    };
    const LinearKalmanResult kept = RunLinearKalman(lin, x0, P0, both);
    EXPECT_EQ(seen, N);
    EXPECT_EQ(kept.x_smooth.size(), static_cast<size_t>(N));
  }
}

}  // namespace
}  // namespace driftlab
