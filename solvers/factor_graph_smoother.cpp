#include "driftlab/solvers/factor_graph_smoother.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "driftlab/core/earth.h"
#include "driftlab/core/format.h"
#include "driftlab/core/input_error.h"
#include "driftlab/core/units.h"
#include "driftlab/estimators/kalman_track.h"
#include "driftlab/estimators/static_estimator.h"
#include "driftlab/ins/ins_runner.h"
#include "driftlab/ins/strapdown.h"
#include "driftlab/solvers/imu_preintegration.h"
#include "driftlab/solvers/nav_factors.h"
#include "driftlab/solvers/smoother_factors.h"

namespace driftlab::solvers {

namespace {

using Clock = std::chrono::steady_clock;
using Vec6 = Eigen::Matrix<double, kBiasBlock, 1>;
constexpr double kToDegH = units::kRadPerSecToDegPerHour;
constexpr int kNodeTangent = 9;  // attitude 3, velocity 3, position 3
/// Largest first-order bias correction of one interval's attitude (rad) before the
/// preintegration is redone at the new bias: its neglected second-order part is ~1e-10 rad.
constexpr double kMaxBiasCorrectionRad = 1e-5;
/// Largest mean post-fit GNSS velocity NIS (2 degrees of freedom) of a fit reported as an
/// estimate: three times its expectation.
constexpr double kMaxMeanNis = 6.0;
/// A fit with a larger mean is still an estimate when its misfit is a few outliers: at most this
/// share of the epochs beyond the robust scale (exp(-scale^2 / 2) = 1.1 % at the truth with
/// 3 sigma) and a mean below kMaxMeanNis with each epoch capped at the scale squared.
constexpr double kMaxOutlierShare = 0.05;

double Seconds(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Node {
  TimeNs t_ns = 0;
  long gnss = -1;  ///< index of the GNSS epoch at the node, or -1
};

/// A GNSS epoch between nodes: a factor on the preceding node through a partial interval.
struct OffsetMeasurement {
  size_t node = 0;
  size_t gnss = 0;
};

/// Nodes: the initial time, then the GNSS epochs at least node_interval_s apart, and through
/// gaps one every max(max_prediction_gap_s, node_interval_s).
void PlaceNodes(const Flight& flight, const SmootherOptions& o, std::vector<Node>* nodes,
                std::vector<OffsetMeasurement>* offsets) {
  nodes->clear();
  offsets->clear();
  nodes->push_back({flight.initial.t_ns, -1});
  const double gap_s = std::max(o.max_prediction_gap_s, o.node_interval_s);
  const TimeNs gap_ns = static_cast<TimeNs>(std::llround(gap_s * 1e9));
  const TimeNs t_end = flight.imu.empty() ? flight.initial.t_ns : flight.imu.back().t_ns;
  for (size_t g = 0; g < flight.gnss.size(); ++g) {
    const TimeNs t = flight.gnss[g].t_ns;
    if (t <= flight.initial.t_ns || t > t_end) continue;
    while (t - nodes->back().t_ns > gap_ns) nodes->push_back({nodes->back().t_ns + gap_ns, -1});
    if (t == nodes->back().t_ns && nodes->back().gnss < 0) {
      nodes->back().gnss = static_cast<long>(g);
    } else if (t > nodes->back().t_ns &&
               DtSeconds(nodes->back().t_ns, t) >= o.node_interval_s - 1e-6) {
      nodes->push_back({t, static_cast<long>(g)});
    } else {
      offsets->push_back({nodes->size() - 1, g});
    }
  }
}

/// Walks the IMU records and preintegrates (t_a, t_b]; the cursor is the record that holds
/// t_a (records are (t_{k-1}, t_k]). The increments at the linearisation point are made as the
/// walk reaches them (MakeImuIncrement), not held for the whole flight.
class Integrator {
 public:
  Integrator(const Flight& f, const Vec3& drift0_b, const Vec3& bias0_b, double arw, double vrw)
      : f_(f), drift0_b_(drift0_b), bias0_b_(bias0_b), arw_(arw), vrw_(vrw) {}
  TimeNs Start(size_t k) const { return k == 0 ? f_.initial.t_ns : f_.imu[k - 1].t_ns; }
  /// Advances *k to the record that holds t_b.
  void Integrate(TimeNs t_a, TimeNs t_b, size_t* k, NavInterval* m) const {
    const size_t n = f_.imu.size();
    while (*k < n && f_.imu[*k].t_ns <= t_a) ++*k;
    size_t last = std::min(*k, n - 1);
    ImuIncrement inc = Inc(last);
    while (*k < n && Start(*k) < t_b) {
      const TimeNs s = Start(*k), e = f_.imu[*k].t_ns;
      const double share =
          static_cast<double>(std::min(e, t_b) - std::max(s, t_a)) / static_cast<double>(e - s);
      if (*k != last) inc = Inc(*k);
      m->pre.Add(inc, share, arw_, vrw_);
      last = *k;
      if (e <= t_b) {
        ++*k;
      } else {
        break;
      }
    }
    m->w_ib_b_end = inc.w_ib_b();
  }
  /// The corrected body rate at t (the record that holds it).
  Vec3 RateAt(TimeNs t) const {
    const auto it = std::lower_bound(f_.imu.begin(), f_.imu.end(), t,
                                     [](const ImuSample& s, TimeNs x) { return s.t_ns < x; });
    const size_t k = std::min<size_t>(it - f_.imu.begin(), f_.imu.size() - 1);
    return Inc(k).w_ib_b();
  }

 private:
  ImuIncrement Inc(size_t k) const {
    return MakeImuIncrement(f_.imu, k, f_.initial.t_ns, drift0_b_, bias0_b_);
  }
  const Flight& f_;
  const Vec3 drift0_b_, bias0_b_;
  double arw_, vrw_;
};

/// The starting trajectory at the nodes: the mechanization with the Kalman filter's drift and
/// accelerometer bias, its horizontal velocity and position reset to GNSS at every GNSS node.
std::vector<NavState> InitialNodes(const Flight& flight, const std::vector<Node>& nodes,
                                   const Vec3& drift_b, const Vec3& bias_b) {
  std::vector<NavState> out(nodes.size());
  Strapdown ins(flight.initial);
  ins.SetGyroDrift(drift_b);
  ins.SetAccelBias(bias_b);
  ins.SetVerticalDamping(flight.ins.vertical, flight.ins.vertical_time_constant_s);
  out[0] = flight.initial;
  size_t n = 1;
  for (const ImuSample& s : flight.imu) {
    if (n >= nodes.size()) break;
    ins.Update(s);
    while (n < nodes.size() && nodes[n].t_ns <= s.t_ns) {
      NavState at = Interpolate(ins.previous_state(), ins.state(), nodes[n].t_ns);
      if (nodes[n].gnss >= 0) {
        const GnssSample& g0 = flight.gnss[static_cast<size_t>(nodes[n].gnss)];
        const GnssSample g = AtImu(g0, at, ins.w_ib_b(), flight.model.lever_arm_b_m);
        NavState cur = ins.state();
        cur.v_n.head<2>() -= at.v_n.head<2>() - g.v_n.head<2>();
        cur.lat_rad -= at.lat_rad - g.lat_rad;
        cur.lon_rad -= at.lon_rad - g.lon_rad;
        ins.Reset(cur);
        ins.SetHeightReference(g.t_ns, g.h_m, g.v_n.z());
        at.v_n.head<2>() = g.v_n.head<2>();
        at.lat_rad = g.lat_rad;
        at.lon_rad = g.lon_rad;
      }
      out[n++] = at;
    }
  }
  for (; n < nodes.size(); ++n) out[n] = ins.state();  // not reached: nodes lie in the IMU span
  return out;
}

/// The drift (and accelerometer-bias) start from the closed-loop Kalman filter; zero if it
/// fails or gives nothing finite.
void KalmanStart(const Flight& flight, const SmootherOptions& o, Vec3* drift_b, Vec3* bias_b) {
  *drift_b = Vec3::Zero();
  *bias_b = Vec3::Zero();
  KalmanOptions ko;
  ko.mode = KalmanMode::kClosedLoop;
  ko.model = o.model;
  ko.projection = o.projection;
  ko.accel_bias_states = o.accel_bias_states;
  ko.propagation_interval_s = o.propagation_interval_s;
  ko.max_prediction_gap_s = o.max_prediction_gap_s;
  ko.arw_deg_per_sqrt_h = o.arw_deg_per_sqrt_h > 0.0 ? o.arw_deg_per_sqrt_h : ko.arw_deg_per_sqrt_h;
  ko.vrw_mps_per_sqrt_h = o.vrw_mps_per_sqrt_h > 0.0 ? o.vrw_mps_per_sqrt_h : ko.vrw_mps_per_sqrt_h;
  ko.drift_sigma_deg_per_h = o.prior_drift_sigma_deg_per_h > 0.0
                                 ? o.prior_drift_sigma_deg_per_h
                                 : std::max(flight.model.drift_sigma_deg_per_h, 1.0);
  ko.attitude_sigma_deg = std::max(o.prior_tilt_sigma_deg, 0.01);
  // The filter's linear model needs a small initial heading error; with no heading prior the
  // graph itself settles the heading.
  ko.heading_sigma_deg = std::clamp(o.prior_heading_sigma_deg, 0.01, 10.0);
  ko.velocity_sigma_mps = std::max(o.prior_velocity_sigma_mps, 0.01);
  if (o.accel_bias_states && o.prior_accel_bias_sigma_mps2 > 0.0)
    ko.accel_bias_sigma_mps2 = o.prior_accel_bias_sigma_mps2;
  std::string why;
  if (!ko.Validate(&why)) return;
  try {
    const KalmanTrack tr = RunKalmanClosedLoop(flight, ko, false);
    // A diverged filter (its drift beyond any gyro's) would start the graph worse than zero.
    if (!tr.drift_b.empty() && tr.drift_b.back().allFinite() &&
        tr.drift_b.back().cwiseAbs().maxCoeff() * kToDegH < units::kMaxDriftDegPerH)
      *drift_b = tr.drift_b.back();
    if (o.accel_bias_states && tr.accel_bias_b.allFinite())
      *bias_b = Vec3(tr.accel_bias_b.x(), tr.accel_bias_b.y(), 0.0);
  } catch (const std::exception&) {
    // leave the zero start
  }
}

std::unique_ptr<ceres::LossFunction> MakeLoss(const SmootherOptions& o) {
  switch (o.robust_loss) {
    case SmootherRobustLoss::kHuber:
      return std::make_unique<ceres::HuberLoss>(o.robust_loss_scale);
    case SmootherRobustLoss::kCauchy:
      return std::make_unique<ceres::CauchyLoss>(o.robust_loss_scale);
    case SmootherRobustLoss::kNone:
      break;
  }
  return nullptr;
}

/// The graph of one outer pass.
class Graph {
 public:
  Graph(const Flight& flight, const SmootherOptions& o, const std::vector<Node>& nodes,
        const std::vector<OffsetMeasurement>& offsets,
        const std::vector<StaticSegmentEstimate>& rests, const std::vector<NavState>& states,
        const Vec6& bias)
      : flight_(flight), o_(o), nodes_(nodes), offsets_(offsets), rests_(rests) {
    const size_t n = nodes.size();
    q_.resize(4 * n);
    v_.resize(3 * n);
    p_.resize(3 * n);
    for (size_t i = 0; i < n; ++i) SetNode(i, states[i]);
    Eigen::Map<Vec6> b(b_);
    b = bias;
    Build(states);
  }

  ceres::Solver::Summary Solve() {
    ceres::Solver::Options so;
    so.minimizer_type = ceres::TRUST_REGION;
    so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    so.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
    so.initial_trust_region_radius = o_.solver.initial_trust_region_radius;
    so.max_trust_region_radius = std::max(1e16, o_.solver.initial_trust_region_radius);
    so.max_num_iterations = o_.solver.max_num_iterations;
    so.function_tolerance = o_.solver.function_tolerance;
    so.gradient_tolerance = o_.solver.gradient_tolerance;
    so.parameter_tolerance = o_.solver.parameter_tolerance;
    so.num_threads = o_.solver.num_threads;
    so.logging_type = ceres::SILENT;
    std::string why;
    if (!so.IsValid(&why)) throw std::runtime_error("smoother: Ceres options: " + why);
    ceres::Solver::Summary summary;
    ceres::Solve(so, problem_.get(), &summary);
    return summary;
  }

  NavState State(size_t i) const {
    NavState s;
    s.t_ns = nodes_[i].t_ns;
    s.q_n_b = QuatFromWxyz(q_[4 * i + 3], q_[4 * i], q_[4 * i + 1], q_[4 * i + 2]).normalized();
    s.v_n = Eigen::Map<const Vec3>(&v_[3 * i]);
    s.lat_rad = p_[3 * i];
    s.lon_rad = p_[3 * i + 1];
    s.h_m = p_[3 * i + 2];
    return s;
  }
  Vec6 Bias() const { return Eigen::Map<const Vec6>(b_); }
  double longest_interval_s() const { return longest_s_; }
  long num_parameters() const { return problem_->NumParameters(); }
  long num_residual_blocks() const { return problem_->NumResidualBlocks(); }
  long num_residuals() const { return problem_->NumResiduals(); }
  int zupt_factors() const { return zupt_factors_; }
  int vertical_drift_factors() const { return vertical_drift_factors_; }
  int bias_tangent() const { return o_.accel_bias_states ? 5 : 3; }

  /// Information of [node_0; bias tangent] with nodes 1..N eliminated (the graph is a chain
  /// with one border block), from J^T J at the solution with the robust weights applied.
  Eigen::MatrixXd MarginalInformation() const {
    // Residual block by residual block (tangent-space Jacobians, robust weights applied): no
    // Jacobian of the whole problem in memory.
    const int kc = bias_tangent();
    const int nb = static_cast<int>(nodes_.size());
    using MatN = Eigen::Matrix<double, kNodeTangent, kNodeTangent>;
    using MatC = Eigen::Matrix<double, kNodeTangent, Eigen::Dynamic, 0, kNodeTangent, 5>;
    std::vector<MatN> D(nb, MatN::Zero()), O(nb, MatN::Zero());
    std::vector<MatC> C(nb, MatC::Zero(kNodeTangent, kc));
    Eigen::MatrixXd N_cc = Eigen::MatrixXd::Zero(kc, kc);
    std::vector<ceres::ResidualBlockId> ids;
    problem_->GetResidualBlocks(&ids);
    std::vector<double*> blocks;
    // Up to 9 rows (the IMU factor), 2 per epoch for the GNSS epochs of a node interval.
    using RowJ = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    std::vector<RowJ> jac(8);
    Eigen::MatrixXd v;
    std::vector<double> residuals;
    for (const ceres::ResidualBlockId id : ids) {
      blocks.clear();
      problem_->GetParameterBlocksForResidualBlock(id, &blocks);
      const int rows = problem_->GetCostFunctionForResidualBlock(id)->num_residuals();
      if (blocks.size() > jac.size()) throw std::logic_error("smoother: unexpected residual block");
      // Node of each block (or -1: the bias) and its column in the node's tangent.
      int a = -1;
      for (double* p : blocks)
        if (p != b_) {
          const int node = NodeOf(p);
          a = a < 0 ? node : std::min(a, node);
        }
      double* jp[8] = {nullptr};
      for (size_t b = 0; b < blocks.size(); ++b) {
        jac[b].resize(rows, blocks[b] == b_ ? kc : 3);
        jp[b] = jac[b].data();
      }
      residuals.resize(static_cast<size_t>(rows));
      problem_->EvaluateResidualBlock(id, true, nullptr, residuals.data(), jp);
      v.setZero(rows, 2 * kNodeTangent + 5);
      for (size_t b = 0; b < blocks.size(); ++b) {
        double* p = blocks[b];
        if (p == b_) {
          v.block(0, 2 * kNodeTangent, rows, kc) = jac[b];
          continue;
        }
        const int rel = NodeOf(p) - a;
        if (rel > 1) throw std::logic_error("smoother: a factor spans non-adjacent nodes");
        v.block(0, kNodeTangent * rel + ColumnOf(p), rows, 3) = jac[b];
      }
      const auto va = v.topLeftCorner(rows, kNodeTangent);
      const auto vb = v.block(0, kNodeTangent, rows, kNodeTangent);
      const auto vc = v.block(0, 2 * kNodeTangent, rows, kc);
      N_cc += vc.transpose() * vc;
      if (a < 0) continue;
      D[a] += va.transpose() * va;
      C[a] += va.transpose() * vc;
      if (a + 1 < nb) {
        D[a + 1] += vb.transpose() * vb;
        O[a] += va.transpose() * vb;
        C[a + 1] += vb.transpose() * vc;
      }
    }
    for (int k = nb - 1; k >= 1; --k) {
      const Eigen::LDLT<MatN> ldlt(D[k]);
      if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().array() > 0.0).all())
        return Eigen::MatrixXd::Constant(kNodeTangent + kc, kNodeTangent + kc, kNaN);
      const MatN Ot = O[k - 1].transpose();
      const MatN X = ldlt.solve(Ot);
      const MatC Y = ldlt.solve(C[k]);
      D[k - 1] -= Ot.transpose() * X;
      C[k - 1] -= Ot.transpose() * Y;
      N_cc -= C[k].transpose() * Y;
    }
    Eigen::MatrixXd M(kNodeTangent + kc, kNodeTangent + kc);
    M.topLeftCorner<kNodeTangent, kNodeTangent>() = D[0];
    M.topRightCorner(kNodeTangent, kc) = C[0];
    M.bottomLeftCorner(kc, kNodeTangent) = C[0].transpose();
    M.bottomRightCorner(kc, kc) = N_cc;
    return 0.5 * (M + M.transpose());
  }

  /// ceres::Covariance of the bias block in its tangent space (kc x kc); empty if it fails.
  Eigen::MatrixXd CeresCovariance() const {
    ceres::Covariance::Options co;
    co.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
    co.algorithm_type = ceres::SPARSE_QR;
    co.num_threads = o_.solver.num_threads;
    co.apply_loss_function = true;
    ceres::Covariance cov(co);
    const std::vector<std::pair<const double*, const double*>> blocks = {{b_, b_}};
    if (!cov.Compute(blocks, problem_.get())) return {};
    const int kc = bias_tangent();
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> cc(kc, kc);
    if (!cov.GetCovarianceBlockInTangentSpace(b_, b_, cc.data())) return {};
    return cc;
  }

  /// The post-fit GNSS velocity residual (V_INS - V_GNSS at the antenna, E, N) of every GNSS
  /// velocity factor, in the order of flight.gnss.
  std::vector<std::pair<size_t, Eigen::Vector2d>> VelocityResiduals() const {
    std::vector<std::pair<size_t, Eigen::Vector2d>> out;
    out.reserve(gnss_ids_.size());
    for (const GnssFactorRef& g : gnss_factors_) {
      const double* params[3] = {&q_[4 * g.node], &v_[3 * g.node], b_};  // (q, v) at a node
      // r = R^-1/2 (v - z): back to m/s with R^1/2 = sigma I.
      if (g.single) {
        Eigen::Vector2d r;
        g.single->Evaluate(params, r.data(), nullptr);
        out.emplace_back(gnss_ids_[g.first], r * flight_.gnss[gnss_ids_[g.first]].sigma_v_mps);
        continue;
      }
      for (size_t e = 0; e < g.interval->num_epochs(); ++e)
        out.emplace_back(gnss_ids_[g.first + e],
                         g.interval->EpochResidual(e, params) *
                             flight_.gnss[gnss_ids_[g.first + e]].sigma_v_mps);
    }
    std::sort(out.begin(), out.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    return out;
  }

 private:
  /// A GNSS velocity residual block: one epoch (single) or the epochs of a node interval;
  /// gnss_ids_[first...] are the flight's GNSS indices of its epochs.
  struct GnssFactorRef {
    size_t node;
    const AnalyticGnssVelocityFactor* single;
    const GnssVelocityIntervalFactor* interval;
    size_t first;
  };

  /// The node of a node parameter block, and its first column in the node's tangent.
  int NodeOf(const double* p) const {
    if (p >= q_.data() && p < q_.data() + q_.size()) return static_cast<int>((p - q_.data()) / 4);
    if (p >= v_.data() && p < v_.data() + v_.size()) return static_cast<int>((p - v_.data()) / 3);
    return static_cast<int>((p - p_.data()) / 3);
  }
  int ColumnOf(const double* p) const {
    if (p >= q_.data() && p < q_.data() + q_.size()) return 0;
    if (p >= v_.data() && p < v_.data() + v_.size()) return 3;
    return 6;
  }

  void SetNode(size_t i, const NavState& s) {
    q_[4 * i] = s.q_n_b.x();
    q_[4 * i + 1] = s.q_n_b.y();
    q_[4 * i + 2] = s.q_n_b.z();
    q_[4 * i + 3] = s.q_n_b.w();
    Eigen::Map<Vec3> v(&v_[3 * i]);
    v = s.v_n;
    p_[3 * i] = s.lat_rad;
    p_[3 * i + 1] = s.lon_rad;
    p_[3 * i + 2] = s.h_m;
  }

  void Build(const std::vector<NavState>& states) {
    const SmootherOptions& o = o_;
    const Vec6 bias = Bias();
    const double arw = o.arw_deg_per_sqrt_h * units::kDegPerSqrtHourToRadPerSqrtSec;
    const double vrw = o.vrw_mps_per_sqrt_h * units::kMpsPerSqrtHourToMpsPerSqrtSec;
    const Integrator integ(flight_, bias.head<3>(), bias.tail<3>(), arw, vrw);
    loss_ = MakeLoss(o);
    ceres::Problem::Options po;
    po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    problem_ = std::make_unique<ceres::Problem>(po);
    quat_manifold_ = std::make_unique<ceres::EigenQuaternionManifold>();
    std::vector<int> fixed = {5};  // the vertical accelerometer bias is not estimated
    if (!o.accel_bias_states) fixed = {3, 4, 5};
    bias_manifold_ = std::make_unique<ceres::SubsetManifold>(kBiasBlock, fixed);
    const size_t n = nodes_.size();
    for (size_t i = 0; i < n; ++i) {
      problem_->AddParameterBlock(&q_[4 * i], 4, quat_manifold_.get());
      problem_->AddParameterBlock(&v_[3 * i], 3);
      problem_->AddParameterBlock(&p_[3 * i], 3);
    }
    problem_->AddParameterBlock(b_, kBiasBlock, bias_manifold_.get());

    // Prior on the first node: the flight's initial state with the flight model's sigmas.
    NavInterval frame0;
    SetNavFrameRates(flight_.initial, flight_.initial, &frame0);
    const double tilt = units::DegToRad(o.prior_tilt_sigma_deg);
    problem_->AddResidualBlock(
        NavPriorFactor::Create(flight_.initial,
                               Vec3(tilt, tilt, units::DegToRad(o.prior_heading_sigma_deg)),
                               o.prior_velocity_sigma_mps, flight_.model.position_sigma_m,
                               frame0.m_per_rad_lat, frame0.m_per_rad_lon),
        nullptr, &q_[0], &v_[0], &p_[0]);
    Vec6 sigma_b = Vec6::Zero();
    sigma_b.head<3>().setConstant(units::DegPerHourToRadPerSec(o.prior_drift_sigma_deg_per_h));
    if (o.accel_bias_states) sigma_b.segment<2>(3).setConstant(o.prior_accel_bias_sigma_mps2);
    if ((sigma_b.array() > 0.0).any())
      problem_->AddResidualBlock(BiasPriorFactor::Create(Vec6::Zero(), sigma_b), nullptr, b_);

    const Vec3& lever = flight_.model.lever_arm_b_m;
    size_t oi = 0;  // the next of offsets_
    // One GNSS velocity epoch on its own (at a node, or at the time of one): a residual block
    // under the problem's robust loss.
    auto add_single = [&](size_t node, size_t g, const NavInterval& m) {
      const GnssSample& s = flight_.gnss[g];
      auto* f = new AnalyticGnssVelocityFactor(m, lever, s.v_n.head<2>(), s.sigma_v_mps,
                                               o.accel_bias_states);
      if (f->has_bias_block()) {
        problem_->AddResidualBlock(f, loss_.get(), &q_[4 * node], &v_[3 * node], b_);
      } else {
        problem_->AddResidualBlock(f, loss_.get(), &q_[4 * node], &v_[3 * node]);
      }
      gnss_factors_.push_back({node, f, nullptr, gnss_ids_.size()});
      gnss_ids_.push_back(g);
    };
    // The epochs inside one node interval, through the running preintegration from the node at
    // their time, as one residual block with the robust loss on each epoch.
    auto add_interval = [&](size_t node, const IntervalFrame& frame, TimeNs t_a, size_t* k,
                            NavInterval* m) {
      std::unique_ptr<GnssVelocityIntervalFactor> f;
      std::vector<size_t> ids;  // the flight's GNSS index of each of f's epochs
      for (; oi < offsets_.size() && offsets_[oi].node == node; ++oi) {
        const size_t g = offsets_[oi].gnss;
        const GnssSample& s = flight_.gnss[g];
        integ.Integrate(t_a, s.t_ns, k, m);
        t_a = s.t_ns;
        if (!(m->pre.dt_s() > 0.0)) {  // an epoch at the node's own time
          add_single(node, g, *m);
          continue;
        }
        if (!f) {
          size_t epochs = 0;
          while (oi + epochs < offsets_.size() && offsets_[oi + epochs].node == node) ++epochs;
          f = std::make_unique<GnssVelocityIntervalFactor>(frame, loss_.get(), epochs);
        }
        f->Add(*m, lever, s.v_n.head<2>(), s.sigma_v_mps, o.accel_bias_states);
        ids.push_back(g);
      }
      if (!f) return t_a;
      gnss_factors_.push_back({node, nullptr, f.get(), gnss_ids_.size()});
      gnss_ids_.insert(gnss_ids_.end(), ids.begin(), ids.end());
      problem_->AddResidualBlock(f.release(), nullptr, &q_[4 * node], &v_[3 * node], b_);
      return t_a;
    };

    // IMU factors between consecutive nodes; the GNSS epochs between two nodes are velocity
    // factors on the first through the running preintegration at their time (one pass, O(N)).
    size_t k = 0;
    longest_s_ = 0.0;
    for (size_t i = 0; i + 1 < n; ++i) {
      NavInterval m;
      m.pre = ImuPreintegration(bias.head<3>(), bias.tail<3>());
      SetNavFrameRates(states[i], states[i + 1], &m);
      const TimeNs t_a = add_interval(i, IntervalFrame::Of(m), nodes_[i].t_ns, &k, &m);
      integ.Integrate(t_a, nodes_[i + 1].t_ns, &k, &m);
      longest_s_ = std::max(longest_s_, m.pre.dt_s());
      problem_->AddResidualBlock(AnalyticImuFactor::Create(m, o.accel_bias_states), nullptr,
                                 &q_[4 * i], &v_[3 * i], &p_[3 * i], &q_[4 * (i + 1)],
                                 &v_[3 * (i + 1)], &p_[3 * (i + 1)], b_);
    }
    // GNSS epochs after the last node: the same, with the frame at the last node.
    {
      NavInterval m;
      m.pre = ImuPreintegration(bias.head<3>(), bias.tail<3>());
      SetNavFrameRates(states[n - 1], states[n - 1], &m);
      add_interval(n - 1, IntervalFrame::Of(m), nodes_[n - 1].t_ns, &k, &m);
    }

    // GNSS velocity and height (or position) at the GNSS nodes.
    for (size_t i = 0; i < n; ++i) {
      if (nodes_[i].gnss < 0) continue;
      const size_t g = static_cast<size_t>(nodes_[i].gnss);
      NavInterval m;
      m.pre = ImuPreintegration(bias.head<3>(), bias.tail<3>());
      SetNavFrameRates(states[i], states[i], &m);
      m.w_ib_b_end = integ.RateAt(nodes_[i].t_ns);
      add_single(i, g, m);
      const GnssSample& s = flight_.gnss[g];
      if (o.use_gnss_position) {
        problem_->AddResidualBlock(
            GnssPositionFactor<3>::Create(s.lat_rad, s.lon_rad, s.h_m, m.m_per_rad_lat,
                                          m.m_per_rad_lon, lever, s.sigma_pos_m),
            nullptr, &q_[4 * i], &p_[3 * i]);
      } else {
        problem_->AddResidualBlock(
            GnssPositionFactor<1>::Create(s.lat_rad, s.lon_rad, s.h_m, m.m_per_rad_lat,
                                          m.m_per_rad_lon, lever, s.sigma_pos_m),
            nullptr, &q_[4 * i], &p_[3 * i]);
      }
    }

    // Stationary segments (stationary.zupt), as the Kalman filter has them: zero velocity at the
    // nodes at rest, at most one per zupt_interval_s, under the robust loss (the filter gates its
    // updates), and once per segment its static drift along the body vertical at the segment's
    // first node.
    const StationaryOptions& st = flight_.stationary;
    for (const StaticSegmentEstimate& r : rests_) {
      auto it = std::lower_bound(nodes_.begin(), nodes_.end(), r.from_ns,
                                 [](const Node& a, TimeNs t) { return a.t_ns < t; });
      bool first = true;
      TimeNs last = 0;
      for (; it != nodes_.end() && it->t_ns <= r.to_ns; ++it) {
        const size_t i = static_cast<size_t>(it - nodes_.begin());
        if (first && r.drift_b.allFinite()) {
          const Vec3 up_b = states[i].C_n_b().transpose() * Vec3::UnitZ();
          const double sigma = SigmaAlong(r, up_b);
          if (sigma > 0.0) {
            problem_->AddResidualBlock(
                VerticalDriftFactor::Create(up_b, up_b.dot(r.drift_b), sigma), nullptr, b_);
            ++vertical_drift_factors_;
          }
        }
        if (!first && DtSeconds(last, it->t_ns) < st.zupt_interval_s - 1e-9) continue;
        first = false;
        last = it->t_ns;
        problem_->AddResidualBlock(ZeroVelocityFactor::Create(st.zupt_sigma_mps), loss_.get(),
                                   &v_[3 * i]);
        ++zupt_factors_;
      }
    }
  }

  const Flight& flight_;
  const SmootherOptions& o_;
  const std::vector<Node>& nodes_;
  const std::vector<OffsetMeasurement>& offsets_;
  const std::vector<StaticSegmentEstimate>& rests_;  ///< the stationary segments
  std::vector<double> q_, v_, p_;
  int zupt_factors_ = 0, vertical_drift_factors_ = 0;
  double b_[kBiasBlock] = {0, 0, 0, 0, 0, 0};
  double longest_s_ = 0.0;
  std::unique_ptr<ceres::LossFunction> loss_;
  std::unique_ptr<ceres::Manifold> quat_manifold_, bias_manifold_;
  std::unique_ptr<ceres::Problem> problem_;
  std::vector<GnssFactorRef> gnss_factors_;
  std::vector<size_t> gnss_ids_;
};

/// Drift information (3 x 3) from the information of [node_0; bias]: node 0 and the
/// accelerometer biases marginalised. NaN if node 0's block is singular.
Eigen::Matrix3d DriftInformation(const Eigen::MatrixXd& M, int kc, Eigen::MatrixXd* cov_c) {
  *cov_c = Eigen::MatrixXd::Constant(kc, kc, kNaN);
  if (!M.allFinite()) return Eigen::Matrix3d::Constant(kNaN);
  const Eigen::LDLT<Eigen::MatrixXd> l0(M.topLeftCorner(kNodeTangent, kNodeTangent));
  if (l0.info() != Eigen::Success || !(l0.vectorD().array() > 0.0).all())
    return Eigen::Matrix3d::Constant(kNaN);
  const Eigen::MatrixXd M_0c = M.topRightCorner(kNodeTangent, kc);
  Eigen::MatrixXd S = M.bottomRightCorner(kc, kc) - M_0c.transpose() * l0.solve(M_0c);
  S = 0.5 * (S + S.transpose());
  const Eigen::LDLT<Eigen::MatrixXd> ls(S);
  if (ls.info() == Eigen::Success && (ls.vectorD().array() > 0.0).all())
    *cov_c = ls.solve(Eigen::MatrixXd::Identity(kc, kc));
  if (kc == 3) return S;
  const Eigen::Matrix2d S_bb = S.bottomRightCorner<2, 2>();
  const Eigen::LDLT<Eigen::Matrix2d> lb(S_bb);
  if (lb.info() != Eigen::Success || !(lb.vectorD().array() > 0.0).all())
    return S.topLeftCorner<3, 3>();
  const Eigen::Matrix<double, 3, 2> S_db = S.topRightCorner<3, 2>();
  return S.topLeftCorner<3, 3>() - S_db * lb.solve(S_db.transpose());
}

}  // namespace

SmootherRun RunFactorGraphSmoother(const Flight& flight, const SmootherOptions& o) {
  const auto t_start = Clock::now();
  std::string why;
  if (!o.Validate(&why)) throw InputError(flight.config_path, why);
  if (flight.gnss.empty()) throw InputError(flight.config_path, "smoother: no GNSS epochs");
  if (o.process_noise == SmootherProcessNoise::kZero)
    throw InputError(flight.config_path,
                     "smoother: formulation factor_graph needs process_noise: from_imu (the "
                     "preintegration covariance comes from ARW and VRW)");
  if (!ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE))
    throw std::runtime_error("smoother: this Ceres build has no SuiteSparse support");

  SmootherRun run;
  DriftEstimate& est = run.estimate;
  est.method = "smoother";
  EstimatorDiagnostics& diag = est.diagnostics;
  const int kc = o.accel_bias_states ? 5 : 3;

  std::vector<Node> nodes;
  std::vector<OffsetMeasurement> offsets;
  PlaceNodes(flight, o, &nodes, &offsets);
  if (nodes.size() < 2) throw InputError(flight.config_path, "smoother: no GNSS epoch after t0");

  auto t0 = Clock::now();
  Vec3 drift0, bias0;
  KalmanStart(flight, o, &drift0, &bias0);
  std::vector<NavState> states = InitialNodes(flight, nodes, drift0, bias0);
  const double init_s = Seconds(t0);
  Vec6 bias;
  bias << drift0, bias0;
  diag.figures.emplace_back("start_drift_x_deg_per_h", drift0.x() * kToDegH);
  diag.figures.emplace_back("start_drift_y_deg_per_h", drift0.y() * kToDegH);
  diag.figures.emplace_back("start_drift_z_deg_per_h", drift0.z() * kToDegH);

  const std::vector<StaticSegmentEstimate> rests = flight.stationary.zupt
                                                       ? EstimateStaticSegments(flight)
                                                       : std::vector<StaticSegmentEstimate>{};

  std::unique_ptr<Graph> graph;
  int gn_iterations = 0, passes = 0;
  bool converged = false;
  double build_s = 0.0, solve_s = 0.0, last_step_deg_h = kNaN, final_cost = kNaN;
  std::string ceres_message;
  for (int pass = 1; pass <= o.max_iterations; ++pass) {
    t0 = Clock::now();
    graph.reset();  // one graph in memory at a time
    graph = std::make_unique<Graph>(flight, o, nodes, offsets, rests, states, bias);
    build_s += Seconds(t0);
    t0 = Clock::now();
    const ceres::Solver::Summary sum = graph->Solve();
    solve_s += Seconds(t0);
    passes = pass;
    gn_iterations += static_cast<int>(sum.iterations.size()) - 1;
    final_cost = sum.final_cost;
    ceres_message = sum.message;
    if (!sum.IsSolutionUsable()) break;
    const Vec6 b_new = graph->Bias();
    const Vec3 dd = b_new.head<3>() - bias.head<3>();
    last_step_deg_h = dd.cwiseAbs().maxCoeff() * kToDegH;
    diag.figures.emplace_back("pass_" + std::to_string(pass) + "_ceres_iterations",
                              static_cast<double>(sum.iterations.size()) - 1);
    diag.figures.emplace_back("pass_" + std::to_string(pass) + "_drift_change_deg_per_h",
                              last_step_deg_h);
    for (size_t i = 0; i < nodes.size(); ++i) states[i] = graph->State(i);
    bias = b_new;
    const bool solver_done = sum.termination_type == ceres::CONVERGENCE;
    const bool first_order_ok = dd.norm() * graph->longest_interval_s() < kMaxBiasCorrectionRad;
    if (solver_done && first_order_ok) {
      converged = true;
      break;
    }
    if (!solver_done && first_order_ok) break;  // Ceres ran out of iterations at this bias
  }

  // A solve that stopped in a fit far worse than its own noise model is a local minimum, not
  // an estimate. The test: the post-fit GNSS velocity mismatches, whose NIS has 2 degrees of
  // freedom (less after the fit) at the truth, against the whole flight's mean; or, so that a
  // few outliers (1 % of 5-m/s jumps give a plain mean of 100 on a good fit) are not "no
  // estimate", the mean with each epoch capped at the robust scale squared together with the
  // share of epochs beyond that scale. Measured: good fits 1.2-1.3 % beyond, with 1 % outliers
  // 2.3-2.6 %, the local minimum of a far start 11 % (capped mean 2.85: the robust loss explains
  // a misfit away), the raw X-8 log 32 %, raw Thor 92 %.
  const std::vector<std::pair<size_t, Eigen::Vector2d>> post_fit = graph->VelocityResiduals();
  const double nis_cap = o.robust_loss_scale * o.robust_loss_scale;
  double nis_sum = 0.0, capped_sum = 0.0, beyond = 0.0;
  for (const auto& [g, r] : post_fit) {
    const double nis = r.squaredNorm() / (flight.gnss[g].sigma_v_mps * flight.gnss[g].sigma_v_mps);
    nis_sum += nis;
    capped_sum += std::min(nis, nis_cap);
    beyond += nis > nis_cap ? 1.0 : 0.0;
  }
  const double n_fit = static_cast<double>(post_fit.size());
  const double mean_nis = post_fit.empty() ? kNaN : nis_sum / n_fit;
  const double capped_mean_nis = post_fit.empty() ? kNaN : capped_sum / n_fit;
  const double beyond_share = post_fit.empty() ? kNaN : beyond / n_fit;
  const bool fits =
      mean_nis < kMaxMeanNis || (capped_mean_nis < kMaxMeanNis && beyond_share <= kMaxOutlierShare);
  const double chi2_per_residual = 2.0 * final_cost / static_cast<double>(graph->num_residuals());
  if (converged && !fits) {
    converged = false;
    diag.notes.push_back(
        Format("The factor graph stopped in a fit whose mean GNSS velocity NIS is %.3g (about 2 "
               "or less at the truth) with %.1f %% of the epochs beyond the robust scale (at most "
               "%.0f %% for a fit with outliers): a local minimum, no estimate.",
               mean_nis, 100.0 * beyond_share, 100.0 * kMaxOutlierShare));
  }

  // --- uncertainty and observability ---
  t0 = Clock::now();
  const Eigen::MatrixXd M = graph->MarginalInformation();
  Eigen::MatrixXd cov_elim;
  const Eigen::Matrix3d info = DriftInformation(M, kc, &cov_elim);
  const double info_s = Seconds(t0);
  run.covariance_c_elimination = cov_elim;
  Eigen::MatrixXd cov_c = cov_elim;
  double cov_s = 0.0;
  if (o.covariance == SmootherCovariance::kCeres) {
    t0 = Clock::now();
    const Eigen::MatrixXd cc = graph->CeresCovariance();
    cov_s = Seconds(t0);
    if (cc.size() > 0) {
      cov_c = cc;
    } else {
      diag.notes.push_back(
          "ceres::Covariance failed (rank deficient); the sigmas come from the block "
          "elimination of J^T J instead");
    }
  }
  const bool cov_ok = cov_c.allFinite() && (cov_c.diagonal().array() > 0.0).all();
  run.covariance_c = cov_c;
  Eigen::Matrix3d info_prior = Eigen::Matrix3d::Zero();
  if (o.prior_drift_sigma_deg_per_h > 0.0) {
    const double s = units::DegPerHourToRadPerSec(o.prior_drift_sigma_deg_per_h);
    info_prior = Eigen::Matrix3d::Identity() / (s * s);
  }
  std::vector<TimeNs> t_ns;
  std::vector<double> heading;
  for (size_t i = 1; i < nodes.size(); ++i) {
    t_ns.push_back(nodes[i].t_ns);
    heading.push_back(HeadingOf(states[i].C_n_b()));
  }
  run.observability =
      AnalyseDriftObservability(info, info_prior, MeasureExcitation(flight, t_ns, heading));
  const DriftObservability& obs = run.observability;

  // --- the estimate ---
  const Vec3 drift_b = bias.head<3>();
  const Vec3 bias_b(bias(3), bias(4), 0.0);
  run.drift_b = drift_b;
  run.accel_bias_b = bias_b;
  run.initial = states[0];
  run.applied_initial = states[0];
  run.applied_drift_b = drift_b;
  run.applied_accel_bias_b = bias_b;
  run.t0_ns = nodes[0].t_ns;
  run.last_initial = ErrVec::Zero(kErrorBlock + kc);
  run.nodes = states;
  run.iterations = gn_iterations;
  run.converged = converged;
  est.drift_b = drift_b;
  est.sigma_b = cov_ok ? Vec3(cov_c.diagonal().head<3>().cwiseSqrt()) : Vec3::Constant(kNaN);
  Vec3 undetermined = Vec3::Zero();
  for (const DriftDirection& d : obs.directions)
    if (d.numerically_singular) undetermined += d.axis_b.cwiseAbs2();
  for (int i = 0; i < 3; ++i) {
    if (undetermined(i) > 0.01 || !converged) {  // never a diverged or unfinished solve
      est.drift_b(i) = kNaN;
      est.sigma_b(i) = kNaN;
    }
  }
  // The initial errors in the filter's convention: computed = (I - [Phi x]) true, v -= dV.
  est.has_initial_error = true;
  est.initial_phi_n = LogSO3(states[0].C_n_b() * flight.initial.C_n_b().transpose());
  est.initial_dv_n = Vec3(flight.initial.v_n.x() - states[0].v_n.x(),
                          flight.initial.v_n.y() - states[0].v_n.y(), 0.0);

  // --- residuals along the flight (post-fit, at the antenna) ---
  const bool robust = o.robust_loss != SmootherRobustLoss::kNone;
  diag.gnss_epochs = static_cast<long>(flight.gnss.size());
  for (const auto& [g, r] : post_fit) {
    const GnssSample& s = flight.gnss[g];
    SmoothedEpoch ep;
    ep.t_ns = s.t_ns;
    ep.has_measurement = true;
    ep.z = r;
    ep.R = Eigen::Matrix2d::Identity() * s.sigma_v_mps * s.sigma_v_mps;
    run.epochs.push_back(ep);
    InnovationSample is;
    is.t_ns = s.t_ns;
    is.innov_e_mps = r.x();
    is.innov_n_mps = r.y();
    is.nis = r.squaredNorm() / (s.sigma_v_mps * s.sigma_v_mps);
    is.used = !robust || std::sqrt(is.nis) <= o.robust_loss_scale;
    if (is.used)
      ++diag.updates;
    else
      ++diag.rejected;
    diag.innovations.push_back(is);
  }

  // --- history: the constant estimate, at most once a second ---
  DriftHistorySample h;
  h.drift_b = est.drift_b;
  h.sigma_b = est.sigma_b;
  h.t_ns = flight.initial.t_ns;
  est.history.push_back(h);
  for (size_t i = 1; i < nodes.size(); ++i) {
    if (DtSeconds(est.history.back().t_ns, nodes[i].t_ns) < 1.0 - 1e-9 && i + 1 != nodes.size())
      continue;
    h.t_ns = nodes[i].t_ns;
    est.history.push_back(h);
  }

  // --- figures and words ---
  auto fig = [&](const std::string& k, double v) { diag.figures.emplace_back(k, v); };
  fig("formulation_factor_graph", 1.0);
  fig("iterations", gn_iterations);
  fig("gauss_newton_iterations", gn_iterations);
  fig("preintegration_passes", passes);
  fig("converged", converged ? 1.0 : 0.0);
  fig("last_drift_update_deg_per_h", last_step_deg_h);
  fig("nodes", static_cast<double>(nodes.size()));
  fig("epochs", static_cast<double>(run.epochs.size()));
  fig("parameters", static_cast<double>(graph->num_parameters()));
  fig("residual_blocks", static_cast<double>(graph->num_residual_blocks()));
  fig("stationary_segments", static_cast<double>(rests.size()));
  fig("zupt_factors", graph->zupt_factors());
  fig("vertical_drift_factors", graph->vertical_drift_factors());
  fig("final_cost", final_cost);
  fig("chi2_per_residual", chi2_per_residual);
  fig("gnss_mean_nis", mean_nis);
  fig("gnss_capped_mean_nis", capped_mean_nis);
  fig("gnss_share_beyond_robust_scale", beyond_share);
  fig("rank_deficient", obs.rank_deficient ? 1.0 : 0.0);
  fig("covariance_ok", cov_ok ? 1.0 : 0.0);
  for (int i = 0; i < 3; ++i)
    fig("direction_" + std::to_string(i + 1) + "_sigma_deg_per_h",
        obs.directions[i].sigma_radps * kToDegH);
  fig("initial_phi_e_deg", units::RadToDeg(est.initial_phi_n.x()));
  fig("initial_phi_n_deg", units::RadToDeg(est.initial_phi_n.y()));
  fig("initial_phi_u_deg", units::RadToDeg(est.initial_phi_n.z()));
  fig("initial_dv_e_mps", est.initial_dv_n.x());
  fig("initial_dv_n_mps", est.initial_dv_n.y());
  if (kc == 5) {
    fig("accel_bias_x_mps2", bias_b.x());
    fig("accel_bias_y_mps2", bias_b.y());
    if (cov_ok) {
      fig("accel_bias_x_sigma_mps2", std::sqrt(cov_c(3, 3)));
      fig("accel_bias_y_sigma_mps2", std::sqrt(cov_c(4, 4)));
    }
  }
  fig("initialise_s", init_s);
  fig("build_s", build_s);
  fig("solve_s", solve_s);
  fig("covariance_s", cov_s);
  fig("information_s", info_s);
  fig("covariance_from_ceres", o.covariance == SmootherCovariance::kCeres ? 1.0 : 0.0);

  // The reported estimate (NaN where there is none), never the value a failed solve stopped at.
  const Vec3 d = est.drift_b * kToDegH, s = est.sigma_b * kToDegH;
  std::string& sum = est.summary;
  sum = Format(
      "smoother: factor graph over %.0f nodes (IMU preintegration, ARW %.4g deg/sqrt(h), "
      "VRW %.4g m/s/sqrt(h))",
      static_cast<double>(nodes.size()), o.arw_deg_per_sqrt_h, o.vrw_mps_per_sqrt_h);
  if (robust) {
    sum += o.robust_loss == SmootherRobustLoss::kHuber ? ", Huber" : ", Cauchy";
    sum += Format(" loss at %.3g sigma.\n", o.robust_loss_scale);
  } else {
    sum += ", no robust loss.\n";
  }
  sum += Format("drift [deg/h]: x %.4f +/- %.4f, y %.4f +/- %.4f, z %.4f +/- %.4f\n", d.x(), s.x(),
                d.y(), s.y(), d.z(), s.z());
  sum += converged ? Format(
                         "converged in %d Gauss-Newton iteration(s), %d preintegration "
                         "pass(es)\n",
                         gn_iterations, passes)
                   : Format(
                         "NOT converged after %d Gauss-Newton iterations and %d "
                         "preintegration passes: no estimate reported\n",
                         gn_iterations, passes);
  sum += Format("GNSS epochs: %.0f used, %.0f down-weighted by the robust loss\n",
                static_cast<double>(diag.updates), static_cast<double>(diag.rejected));
  if (!rests.empty())
    sum += Format(
        "Stationary: %zu segment(s), %d zero-velocity factors (%.3g m/s), %d static "
        "vertical-drift factors\n",
        rests.size(), graph->zupt_factors(), flight.stationary.zupt_sigma_mps,
        graph->vertical_drift_factors());
  if (!converged) {
    diag.notes.push_back("The factor graph did not converge (no estimate): " + ceres_message);
    diag.notes.push_back(
        Format("The drift it stopped at was %.1f / %.1f / %.1f deg/h (not an estimate).",
               drift_b.x() * kToDegH, drift_b.y() * kToDegH, drift_b.z() * kToDegH));
  }
  if (!cov_ok) diag.notes.push_back("the drift information is singular: no covariance");
  for (const std::string& line : obs.lines) diag.notes.push_back(line);
  for (const std::string& line : diag.notes) sum += line + "\n";
  est.wall_s = Seconds(t_start);
  return run;
}

}  // namespace driftlab::solvers
