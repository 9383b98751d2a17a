#include "driftlab/solvers/batch_smoother.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "driftlab/estimators/estimator.h"
#include "driftlab/solvers/smoother_factors.h"

namespace driftlab::solvers {

namespace {

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::unique_ptr<ceres::LossFunction> MakeLoss(const SmootherOptions& o) {
  // Ceres applies rho to the squared norm s = |r|^2 of the whitened 2-D residual; a is in sigmas.
  const double a = o.robust_loss_scale;
  switch (o.robust_loss) {
    case SmootherRobustLoss::kHuber:
      return std::make_unique<ceres::HuberLoss>(a);  // s <= a^2: s; else 2 a sqrt(s) - a^2
    case SmootherRobustLoss::kCauchy:
      return std::make_unique<ceres::CauchyLoss>(a);  // a^2 log(1 + s / a^2)
    case SmootherRobustLoss::kNone:
      break;
  }
  return nullptr;
}

template <int kC>
void AddFactors(const LinearizedFlight& lin, ceres::LossFunction* loss, bool zero_noise, double* e,
                double* c, ceres::Problem* problem,
                std::vector<const ceres::CostFunction*>* dynamics) {
  constexpr int n = kErrorBlock + kC;
  if (zero_noise) {
    // e_k = T_k [e_0; c], T_k = A_k ... A_0 (the constant rows of T stay [0 I]).
    Eigen::Matrix<double, n, n> T = Eigen::Matrix<double, n, n>::Identity();
    ErrMat A;
    for (size_t k = 0; k < lin.epochs.size(); ++k) {
      const LinearizedEpoch& ep = lin.epochs[k];
      lin.Transition(k, &A, nullptr);
      T = A * T;
      if (!ep.has_measurement) continue;
      problem->AddResidualBlock(
          ZeroNoiseVelocityResidual<kC>::Create(T.template topRows<kErrorBlock>(), ep.z, ep.R),
          loss, e, c);
    }
    return;
  }
  dynamics->reserve(lin.epochs.size());
  ErrMat A, Qd;
  for (size_t k = 0; k < lin.epochs.size(); ++k) {
    const LinearizedEpoch& ep = lin.epochs[k];
    double* e_prev = e + kErrorBlock * k;
    double* e_k = e_prev + kErrorBlock;
    lin.Transition(k, &A, &Qd);
    DynamicsResidual<kC>* f = DynamicsResidual<kC>::Create(A, Qd);
    dynamics->push_back(f);
    problem->AddResidualBlock(f, nullptr, e_prev, e_k, c);
    if (ep.has_measurement)
      problem->AddResidualBlock(VelocityResidual::Create(ep.z, ep.R), loss, e_k);
  }
}

// dx_k = A_ee dx_k-1 + A_ec c from r = W e_k + J_prev e_k-1 + J_c c (r = 0 for the noise-free
// response): e_k = -W^-1 (J_prev e_k-1 + J_c c).
template <int kC>
void PropagateFactors(const std::vector<const ceres::CostFunction*>& dynamics, const ErrVec& dx0,
                      std::vector<ErrVec>* out) {
  constexpr int n = kErrorBlock + kC;
  const Eigen::Matrix<double, kC, 1> c = dx0.tail<kC>();
  Eigen::Matrix<double, kErrorBlock, 1> e = dx0.head<kErrorBlock>();
  out->assign(dynamics.size(), ErrVec::Zero(n));
  for (size_t k = 0; k < dynamics.size(); ++k) {
    const auto& J = static_cast<const DynamicsResidual<kC>*>(dynamics[k])->J();
    const Eigen::Matrix<double, kErrorBlock, kErrorBlock> W = J.template middleCols<5>(5);
    const Eigen::Matrix<double, kErrorBlock, 1> rhs =
        J.template middleCols<5>(0) * e + J.template middleCols<kC>(10) * c;
    e = -W.template triangularView<Eigen::Lower>().solve(rhs);
    (*out)[k].template head<kErrorBlock>() = e;
    (*out)[k].template tail<kC>() = c;
  }
}

}  // namespace

BatchSmoother::BatchSmoother(const LinearizedFlight& lin, const SmootherPrior& prior,
                             const SmootherOptions& options)
    : options_(options), lin_(&lin) {
  if (!ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)) {
    throw std::runtime_error(
        "smoother: this Ceres build has no SuiteSparse support, which SPARSE_NORMAL_CHOLESKY "
        "and the covariance (SPARSE_QR) need; install Ceres built with SuiteSparse "
        "(Debian: libceres-dev with libsuitesparse-dev)");
  }
  n_ = lin.num_states();
  kc_ = n_ - kErrorBlock;
  if (kc_ != 3 && kc_ != 5)
    throw std::invalid_argument("smoother: expected 8 or 10 error states, got " +
                                std::to_string(n_));
  if (prior.mean.size() != n_ || prior.sigma.size() != n_)
    throw std::invalid_argument("smoother: prior size does not match the linearised flight");
  zero_noise_ = options.process_noise == SmootherProcessNoise::kZero;
  Build(lin, prior);
}

BatchSmoother::~BatchSmoother() = default;

void BatchSmoother::Build(const LinearizedFlight& lin, const SmootherPrior& prior) {
  const auto t0 = std::chrono::steady_clock::now();
  const size_t blocks = zero_noise_ ? 1 : lin.epochs.size() + 1;
  e_.assign(kErrorBlock * blocks, 0.0);
  c_.assign(kc_, 0.0);
  loss_ = MakeLoss(options_);

  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;  // one loss shared by all epochs
  problem_ = std::make_unique<ceres::Problem>(po);
  for (size_t b = 0; b < blocks; ++b) problem_->AddParameterBlock(&e_[kErrorBlock * b], 5);
  problem_->AddParameterBlock(c_.data(), kc_);

  // Prior on e_0, and (if any sigma is set) on c.
  const Eigen::Matrix<double, 5, 1> m_e = prior.mean.head<5>(), s_e = prior.sigma.head<5>();
  problem_->AddResidualBlock(PriorResidual<5>::Create(m_e, s_e), nullptr, &e_[0]);
  if ((prior.sigma.tail(kc_).array() > 0.0).any()) {
    if (kc_ == 3) {
      problem_->AddResidualBlock(
          PriorResidual<3>::Create(prior.mean.tail<3>(), prior.sigma.tail<3>()), nullptr,
          c_.data());
    } else {
      problem_->AddResidualBlock(
          PriorResidual<5>::Create(prior.mean.tail<5>(), prior.sigma.tail<5>()), nullptr,
          c_.data());
    }
  }
  num_epochs_ = lin.epochs.size();
  if (kc_ == 3)
    AddFactors<3>(lin, loss_.get(), zero_noise_, e_.data(), c_.data(), problem_.get(), &dynamics_);
  else
    AddFactors<5>(lin, loss_.get(), zero_noise_, e_.data(), c_.data(), problem_.get(), &dynamics_);

  report_.parameters = problem_->NumParameters();
  report_.residual_blocks = problem_->NumResidualBlocks();
  report_.build_s = Seconds(t0);
}

void BatchSmoother::SetStartingPoint(const ErrVec& x0, const std::vector<ErrVec>& states) {
  if (x0.size() != n_ || (!zero_noise_ && states.size() + 1 != e_.size() / 5)) return;
  Eigen::Map<Eigen::Matrix<double, 5, 1>>(e_.data()) = x0.head<5>();
  Eigen::Map<Eigen::VectorXd>(c_.data(), kc_) = x0.tail(kc_);
  if (zero_noise_) return;
  for (size_t k = 0; k < states.size(); ++k) {
    if (states[k].size() != n_) return;
    Eigen::Map<Eigen::Matrix<double, 5, 1>> e_k(&e_[5 * (k + 1)]);
    e_k = states[k].head<5>();
  }
}

void BatchSmoother::SetAttitudeStepDamping(double sigma_rad) {
  if (damping_id_ != nullptr) {
    problem_->RemoveResidualBlock(static_cast<ceres::ResidualBlockId>(damping_id_));
    damping_id_ = nullptr;
  }
  if (!(sigma_rad > 0.0)) return;
  Eigen::Matrix<double, 5, 1> sigma;
  sigma << 0.0, 0.0, sigma_rad, sigma_rad, sigma_rad;
  damping_id_ = problem_->AddResidualBlock(
      PriorResidual<5>::Create(Eigen::Matrix<double, 5, 1>::Zero(), sigma), nullptr, e_.data());
}

const BatchSolveReport& BatchSmoother::Solve(int max_iterations) {
  const auto t0 = std::chrono::steady_clock::now();
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  // The factor graph is sparse (block tridiagonal plus one dense constant block); Q = 0 leaves
  // e_0 and c only, a small dense least-squares problem.
  so.linear_solver_type = zero_noise_ ? ceres::DENSE_QR : ceres::SPARSE_NORMAL_CHOLESKY;
  so.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  so.initial_trust_region_radius = options_.solver.initial_trust_region_radius;
  so.max_trust_region_radius = std::max(1e16, options_.solver.initial_trust_region_radius);
  so.max_num_iterations = max_iterations > 0
                              ? std::min(max_iterations, options_.solver.max_num_iterations)
                              : options_.solver.max_num_iterations;
  so.function_tolerance = options_.solver.function_tolerance;
  so.gradient_tolerance = options_.solver.gradient_tolerance;
  so.parameter_tolerance = options_.solver.parameter_tolerance;
  so.num_threads = options_.solver.num_threads;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  std::string why;
  if (!so.IsValid(&why)) throw std::runtime_error("smoother: Ceres options: " + why);

  ceres::Solver::Summary summary;
  ceres::Solve(so, problem_.get(), &summary);
  if (!summary.IsSolutionUsable())
    throw std::runtime_error("smoother: Ceres found no usable solution: " + summary.message);
  report_.ceres_iterations = static_cast<int>(summary.iterations.size()) - 1;
  report_.initial_cost = summary.initial_cost;
  report_.final_cost = summary.final_cost;
  report_.ceres_message = summary.message;
  report_.ceres_report = summary.FullReport();

  // States along the flight.
  if (zero_noise_) {
    states_ = Propagate(Initial());
  } else {
    const Eigen::VectorXd c = Constants();
    states_.assign(num_epochs_, ErrVec::Zero(n_));
    for (size_t k = 0; k < num_epochs_; ++k) {
      states_[k].head<5>() = Eigen::Map<const Eigen::Matrix<double, 5, 1>>(&e_[5 * (k + 1)]);
      states_[k].tail(kc_) = c;
    }
  }
  report_.solve_s = Seconds(t0);
  return report_;
}

std::vector<ErrVec> BatchSmoother::Propagate(const ErrVec& dx0) const {
  std::vector<ErrVec> out;
  if (zero_noise_) {
    ErrVec x = dx0;
    out.reserve(lin_->epochs.size());
    ErrMat A;
    for (size_t k = 0; k < lin_->epochs.size(); ++k) {
      lin_->Transition(k, &A, nullptr);
      out.push_back(x = A * x);
    }
  } else if (kc_ == 3) {
    PropagateFactors<3>(dynamics_, dx0, &out);
  } else {
    PropagateFactors<5>(dynamics_, dx0, &out);
  }
  return out;
}

ErrVec BatchSmoother::Initial() const {
  ErrVec x(n_);
  x.head<5>() = Eigen::Map<const Eigen::Matrix<double, 5, 1>>(e_.data());
  x.tail(kc_) = Constants();
  return x;
}

Eigen::VectorXd BatchSmoother::Constants() const {
  return Eigen::Map<const Eigen::VectorXd>(c_.data(), kc_);
}

std::vector<double*> BatchSmoother::ErrorBlocks() const {
  std::vector<double*> b;
  b.reserve(e_.size() / 5);
  for (size_t i = 0; i < e_.size(); i += 5) b.push_back(const_cast<double*>(&e_[i]));
  return b;
}

ConstantCovariance BatchSmoother::Covariance() const {
  const auto t0 = std::chrono::steady_clock::now();
  ConstantCovariance out;
  ceres::Covariance::Options co;
  co.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  co.algorithm_type = zero_noise_ ? ceres::DENSE_SVD : ceres::SPARSE_QR;
  co.num_threads = options_.solver.num_threads;
  co.apply_loss_function = true;
  ceres::Covariance cov(co);
  const double* c = c_.data();
  const double* e0 = e_.data();
  const std::vector<std::pair<const double*, const double*>> blocks = {{c, c}, {e0, e0}, {e0, c}};
  out.ok = cov.Compute(blocks, problem_.get());
  if (out.ok) {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> cc(kc_, kc_), ee(5, 5),
        ec(5, kc_);
    out.ok = cov.GetCovarianceBlock(c, c, cc.data()) && cov.GetCovarianceBlock(e0, e0, ee.data()) &&
             cov.GetCovarianceBlock(e0, c, ec.data());
    out.cc = cc;
    out.e0 = ee;
    out.e0_c = ec;
  }
  if (!out.ok) {
    out.message =
        "ceres::Covariance failed: the Jacobian is rank deficient (some combination of the "
        "drifts and initial errors is not determined by this flight)";
    out.cc = Eigen::MatrixXd::Constant(kc_, kc_, kNaN);
    out.e0 = Eigen::MatrixXd::Constant(5, 5, kNaN);
    out.e0_c = Eigen::MatrixXd::Constant(5, kc_, kNaN);
  }
  out.wall_s = Seconds(t0);
  return out;
}

Eigen::MatrixXd BatchSmoother::MarginalInformation() const {
  // J at the solution, columns ordered [e_0, e_1, ..., e_N, c]. Every row touches at most two
  // consecutive error blocks and c, so N = J^T J is block tridiagonal in e with a border c:
  //   D_k = N(e_k, e_k), O_k = N(e_k, e_k+1), C_k = N(e_k, c), N_cc.
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = ErrorBlocks();
  eo.parameter_blocks.push_back(const_cast<double*>(c_.data()));
  eo.apply_loss_function = true;
  ceres::CRSMatrix J;
  problem_->Evaluate(eo, nullptr, nullptr, nullptr, &J);
  const int nb = static_cast<int>(eo.parameter_blocks.size()) - 1;  // error blocks
  const int c0 = 5 * nb;                                            // first column of c
  using Mat5 = Eigen::Matrix<double, 5, 5>;
  using MatC = Eigen::Matrix<double, 5, Eigen::Dynamic, 0, 5, 5>;
  std::vector<Mat5> D(nb, Mat5::Zero()), O(nb, Mat5::Zero());
  std::vector<MatC> C(nb, MatC::Zero(5, kc_));
  Eigen::MatrixXd N_cc = Eigen::MatrixXd::Zero(kc_, kc_);
  Eigen::Matrix<double, 15, 1> v;  // [e_a; e_a+1; c] entries of one row
  for (int r = 0; r < J.num_rows; ++r) {
    v.setZero();
    int a = -1;
    for (int p = J.rows[r]; p < J.rows[r + 1]; ++p) {
      const int col = J.cols[p];
      if (col >= c0) {
        v(10 + col - c0) = J.values[p];
      } else {
        if (a < 0) a = col / 5;
        const int rel = col - 5 * a;
        if (rel >= 10) throw std::logic_error("smoother: a factor spans non-adjacent epochs");
        v(rel) = J.values[p];
      }
    }
    const Eigen::Matrix<double, 5, 1> va = v.head<5>(), vb = v.segment<5>(5);
    const Eigen::VectorXd vc = v.segment(10, kc_);
    N_cc += vc * vc.transpose();
    if (a < 0) continue;
    D[a] += va * va.transpose();
    C[a] += va * vc.transpose();
    if (a + 1 < nb) {
      D[a + 1] += vb * vb.transpose();
      O[a] += va * vb.transpose();
      C[a + 1] += vb * vc.transpose();
    }
  }
  // Eliminate e_N, ..., e_1: e_k couples e_k-1 (through O_k-1) and c (through C_k).
  for (int k = nb - 1; k >= 1; --k) {
    const Eigen::LDLT<Mat5> ldlt(D[k]);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().array() > 0.0).all())
      return Eigen::MatrixXd::Constant(5 + kc_, 5 + kc_, kNaN);
    const Mat5 Ot = O[k - 1].transpose();  // N(e_k, e_k-1)
    const Mat5 X = ldlt.solve(Ot);
    const MatC Y = ldlt.solve(C[k]);
    D[k - 1] -= Ot.transpose() * X;
    C[k - 1] -= Ot.transpose() * Y;
    N_cc -= C[k].transpose() * Y;
  }
  Eigen::MatrixXd M(5 + kc_, 5 + kc_);
  M.topLeftCorner<5, 5>() = D[0];
  M.topRightCorner(5, kc_) = C[0];
  M.bottomLeftCorner(kc_, 5) = C[0].transpose();
  M.bottomRightCorner(kc_, kc_) = N_cc;
  return 0.5 * (M + M.transpose());
}

}  // namespace driftlab::solvers
