// The smoother's residuals: analytic Jacobians against ceres::GradientChecker (numeric central
// differences) at the origin, at random points and at a near-singular noise covariance, and
// the whitening W^T W = P^-1.
#include "driftlab/solvers/smoother_factors.h"

#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <vector>

#include "driftlab/core/units.h"
#include "driftlab/ins/error_model.h"

namespace driftlab::solvers {
namespace {

// Probe a cost function at `points` (one vector per parameter block) with Euclidean manifolds.
void ExpectJacobiansMatchNumeric(const ceres::CostFunction& f,
                                 const std::vector<std::vector<double>>& points) {
  std::vector<std::unique_ptr<ceres::Manifold>> owned;
  std::vector<const ceres::Manifold*> manifolds;
  for (const std::vector<double>& p : points) {
    owned.push_back(std::make_unique<ceres::EuclideanManifold<ceres::DYNAMIC>>(p.size()));
    manifolds.push_back(owned.back().get());
  }
  ceres::NumericDiffOptions nd;
  nd.relative_step_size = 1e-6;
  const ceres::GradientChecker checker(&f, &manifolds, nd);
  std::vector<const double*> params;
  for (const std::vector<double>& p : points) params.push_back(p.data());
  ceres::GradientChecker::ProbeResults res;
  checker.Probe(params.data(), 1e-7, &res);
  ASSERT_TRUE(res.return_value);
  // Ceres' own verdict is element-wise relative, which central differences cannot meet on the
  // near-zero entries of a whitened row holding entries of 1e6 (round-off ~1e-10 absolute). Judge
  // each row against its largest entry instead: a wrong entry would show as O(1).
  ASSERT_EQ(res.jacobians.size(), points.size());
  for (size_t b = 0; b < points.size(); ++b) {
    const ceres::Matrix& J = res.jacobians[b];
    const ceres::Matrix& Jn = res.numeric_jacobians[b];
    for (int r = 0; r < J.rows(); ++r) {
      const double scale = std::max(1.0, J.row(r).cwiseAbs().maxCoeff());
      EXPECT_LT((J.row(r) - Jn.row(r)).cwiseAbs().maxCoeff() / scale, 1e-8)
          << "block " << b << " row " << r << "\n"
          << res.error_log;
    }
  }
}

std::vector<double> Random(std::mt19937_64& rng, int n, double scale) {
  std::normal_distribution<double> n01;
  std::vector<double> v(n);
  for (double& x : v) x = scale * n01(rng);
  return v;
}

// A realistic transition and noise of one 0.1 s epoch in a coordinated turn at 55.75 N.
void TurnEpoch(int n, ErrMat* A, ErrMat* Qd) {
  ErrorModelOptions m;
  m.accel_bias_states = n == kMaxStates;
  m.arw_rad_per_sqrt_s = 0.005 * units::kDegPerSqrtHourToRadPerSqrtSec;
  m.vrw_mps_per_sqrt_s = 0.01 * units::kMpsPerSqrtHourToMpsPerSqrtSec;
  LinearizationPoint p;
  p.lat_rad = units::DegToRad(55.75);
  p.h_m = 600.0;
  p.v_n = Vec3(30.0, 40.0, 0.5);
  p.f_n = Vec3(1.2, -0.8, 9.81);
  p.C_n_b = Eigen::AngleAxisd(0.3, Vec3::UnitZ()).toRotationMatrix() *
            Eigen::AngleAxisd(0.2, Vec3::UnitY()).toRotationMatrix();
  ErrMat F, Qc;
  ContinuousModel(m, p, &F, &Qc);
  Discretize(F, Qc, 0.1, A, Qd);
}

TEST(SmootherFactors, DynamicsJacobiansMatchNumericDifferentiation) {
  std::mt19937_64 rng(7);
  for (int n : {kNumBaseStates, kMaxStates}) {
    ErrMat A, Qd;
    TurnEpoch(n, &A, &Qd);
    std::unique_ptr<ceres::CostFunction> f3, f5;
    const ceres::CostFunction* f = nullptr;
    if (n == kNumBaseStates) {
      f3.reset(DynamicsResidual<3>::Create(A, Qd));
      f = f3.get();
    } else {
      f5.reset(DynamicsResidual<5>::Create(A, Qd));
      f = f5.get();
    }
    const int kc = n - 5;
    ExpectJacobiansMatchNumeric(*f, {std::vector<double>(5, 0.0), std::vector<double>(5, 0.0),
                                     std::vector<double>(kc, 0.0)});
    for (int trial = 0; trial < 5; ++trial)
      ExpectJacobiansMatchNumeric(
          *f, {Random(rng, 5, 0.1), Random(rng, 5, 0.1), Random(rng, kc, 1e-5)});
  }
}

TEST(SmootherFactors, MeasurementAndPriorJacobiansMatchNumericDifferentiation) {
  std::mt19937_64 rng(8);
  const Eigen::Vector2d z(0.3, -0.2);
  Eigen::Matrix2d R;
  R << 0.0025, 0.0004, 0.0004, 0.0016;
  std::unique_ptr<ceres::CostFunction> v(VelocityResidual::Create(z, R));
  Eigen::Matrix<double, 5, 8> T = Eigen::Matrix<double, 5, 8>::Random();
  std::unique_ptr<ceres::CostFunction> q0(ZeroNoiseVelocityResidual<3>::Create(T, z, R));
  Eigen::Matrix<double, 5, 1> mean, sigma;
  mean << 0.1, -0.1, 1e-3, 2e-3, -1e-2;
  sigma << 0.5, 0.5, 0.01, 0.0, 0.1;  // one component without prior
  std::unique_ptr<ceres::CostFunction> pr(PriorResidual<5>::Create(mean, sigma));
  for (int trial = 0; trial < 5; ++trial) {
    ExpectJacobiansMatchNumeric(*v, {Random(rng, 5, 0.2)});
    ExpectJacobiansMatchNumeric(*q0, {Random(rng, 5, 0.2), Random(rng, 3, 1e-5)});
    ExpectJacobiansMatchNumeric(*pr, {Random(rng, 5, 0.2)});
  }
}

// The residuals carry their weighting: |r|^2 is the Mahalanobis distance of the raw error.
TEST(SmootherFactors, WhiteningGivesTheMahalanobisNorm) {
  ErrMat A, Qd;
  TurnEpoch(kNumBaseStates, &A, &Qd);
  std::unique_ptr<DynamicsResidual<3>> f(DynamicsResidual<3>::Create(A, Qd));
  std::mt19937_64 rng(9);
  const std::vector<double> e0 = Random(rng, 5, 0.1), e1 = Random(rng, 5, 0.1),
                            c = Random(rng, 3, 1e-5);
  const double* p[3] = {e0.data(), e1.data(), c.data()};
  Eigen::Matrix<double, 5, 1> r;
  ASSERT_TRUE(f->Evaluate(p, r.data(), nullptr));
  ErrVec x(8);
  for (int i = 0; i < 5; ++i) x(i) = e0[i];
  for (int i = 0; i < 3; ++i) x(5 + i) = c[i];
  const Eigen::Matrix<double, 5, 1> w =
      Eigen::Map<const Eigen::Matrix<double, 5, 1>>(e1.data()) - (A * x).head<5>();
  const Eigen::Matrix<double, 5, 5> Q = Qd.topLeftCorner(5, 5);
  EXPECT_NEAR(r.squaredNorm(), w.dot(Q.ldlt().solve(w)), 1e-9 * r.squaredNorm());

  // Near-singular: a noise 1e6 times smaller on one axis still whitens exactly.
  Eigen::Matrix2d R;
  R << 1e-8, 0.0, 0.0, 1e-2;
  const Eigen::Matrix2d W = SqrtInformation<2>(R);
  EXPECT_LT(((W.transpose() * W) - R.inverse()).norm() / R.inverse().norm(), 1e-12);
  R(0, 0) = -1.0;
  EXPECT_THROW(SqrtInformation<2>(R), std::invalid_argument);
}

}  // namespace
}  // namespace driftlab::solvers
