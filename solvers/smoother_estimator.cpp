#include "driftlab/solvers/smoother_estimator.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "driftlab/core/format.h"
#include "driftlab/core/input_error.h"
#include "driftlab/core/units.h"
#include "driftlab/ins/strapdown.h"
#include "driftlab/solvers/drift_constancy.h"
#include "driftlab/solvers/factor_graph_smoother.h"
#include "driftlab/solvers/smoother_factors.h"

namespace driftlab::solvers {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

constexpr double kToDegH = units::kRadPerSecToDegPerHour;

/// The initial state corrected by an estimated initial error (Phi, dV), with the mechanization's
/// own convention: computed = (I - [Phi x]) true, so true = Exp(Phi) computed; v -= dV.
NavState CorrectInitial(const NavState& s, const Vec3& phi_n, const Vec3& dv_n) {
  Strapdown ins(s);
  ins.Correct(phi_n, dv_n);
  return ins.state();
}

/// Drift information with the accelerometer biases (if any) marginalised.
Eigen::Matrix3d DriftBlockInformation(const Eigen::MatrixXd& S) {
  if (S.rows() == 3) return S;
  const Eigen::Matrix2d S_bb = S.bottomRightCorner<2, 2>();
  const Eigen::LDLT<Eigen::Matrix2d> ldlt(S_bb);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().array() > 0.0).all())
    return S.topLeftCorner<3, 3>();  // biases undetermined: report the drifts' own block
  const Eigen::Matrix<double, 3, 2> S_db = S.topRightCorner<3, 2>();
  return S.topLeftCorner<3, 3>() - S_db * ldlt.solve(S_db.transpose());
}

/// A stopped iteration whose last step is at least this many of its own sigmas has no solution.
constexpr double kUnsettledStepSigma = 1.0;

}  // namespace

SmootherPrior MakePrior(const SmootherOptions& o) {
  const int n = o.accel_bias_states ? kMaxStates : kNumBaseStates;
  SmootherPrior p;
  p.mean = ErrVec::Zero(n);
  p.sigma = ErrVec::Zero(n);
  p.sigma(kDVE) = p.sigma(kDVN) = o.prior_velocity_sigma_mps;
  p.sigma(kPhiE) = p.sigma(kPhiN) = units::DegToRad(o.prior_tilt_sigma_deg);
  p.sigma(kPhiU) = units::DegToRad(o.prior_heading_sigma_deg);
  for (int i = kDriftX; i <= kDriftZ; ++i)
    p.sigma(i) = units::DegPerHourToRadPerSec(o.prior_drift_sigma_deg_per_h);
  if (o.accel_bias_states)
    p.sigma(kAccelBiasX) = p.sigma(kAccelBiasY) = o.prior_accel_bias_sigma_mps2;
  return p;
}

SmootherRun RunSmoother(const Flight& flight, const SmootherOptions& o) {
  // process_noise: zero is the design card's fit of e_0 and the constant drifts along one
  // mechanization: exactly the linear formulation's model (a factor graph's IMU factors carry
  // the ARW/VRW covariance and would have to be hard constraints). So it runs linear, and says so.
  const bool zero_noise_fallback = o.formulation == SmootherFormulation::kFactorGraph &&
                                   o.process_noise == SmootherProcessNoise::kZero;
  if (o.formulation == SmootherFormulation::kFactorGraph && !zero_noise_fallback) {
    SmootherRun run = RunFactorGraphSmoother(flight, o);
    if (o.ConstancyCheckRuns()) CheckDriftConstancy(flight, o, &run);
    return run;
  }
  const auto t_start = Clock::now();
  std::string why;
  if (!o.Validate(&why)) throw InputError(flight.config_path, why);
  if (flight.gnss.empty()) throw InputError(flight.config_path, "smoother: no GNSS epochs");

  SmootherRun run;
  DriftEstimate& est = run.estimate;
  est.method = "smoother";
  EstimatorDiagnostics& diag = est.diagnostics;
  if (zero_noise_fallback) {
    diag.notes.push_back(
        "process_noise: zero fits only e_0 and the constant drifts along one mechanization: "
        "that is the linear formulation's model, so the smoother ran formulation: linear");
    diag.figures.emplace_back("formulation_linear_for_zero_noise", 1.0);
  }

  const SmootherPrior prior0 = MakePrior(o);
  const int n = static_cast<int>(prior0.mean.size());
  const int kc = n - kErrorBlock;
  LinearizeOptions lo;
  lo.model = o.ErrorModel();
  lo.propagation_interval_s = o.propagation_interval_s;
  lo.max_prediction_gap_s = o.max_prediction_gap_s;

  Vec3 drift_b = Vec3::Zero(), bias_b = Vec3::Zero();
  NavState initial = flight.initial;
  Eigen::Matrix<double, 5, 1> accum_e0 = Eigen::Matrix<double, 5, 1>::Zero();
  double linearize_s = 0.0, build_s = 0.0, solve_s = 0.0, cov_s = 0.0, info_s = 0.0;
  double last_step_deg_h = kNaN;
  double last_step_sigma = kNaN;  // the last Gauss-Newton step in its own sigmas
  ConstantCovariance cov;
  Eigen::MatrixXd M;  // information of [e_0; c], e_1..e_N marginalised
  BatchSolveReport last_report;
  int damped_steps = 0;
  // Warm start of the next solve: the last solution shifted by the correction just applied.
  ErrVec guess0;
  std::vector<ErrVec> guess;

  for (int it = 1; it <= o.max_iterations; ++it) {
    lo.drift_b = drift_b;
    lo.accel_bias_b = bias_b;
    lo.initial = initial;
    auto t0 = Clock::now();
    LinearizedFlight lin = Linearize(flight, lo);
    linearize_s += Seconds(t0);
    // The prior stays on the original initial state and zero constants: relative to this
    // linearisation its mean is minus what has been applied so far.
    SmootherPrior prior = prior0;
    prior.mean.head<5>() = -accum_e0;
    prior.mean.segment<3>(kDriftX) = -drift_b;
    if (kc == 5) prior.mean.tail<2>() = -bias_b.head<2>();

    BatchSmoother bs(lin, prior, o);
    // What the report and the refinement need from the epochs; then, with process noise, the
    // linearised flight (0.9 kB an epoch for 8 states) is released before the solve: the factors
    // hold it all.
    std::vector<SmoothedEpoch> epochs(lin.epochs.size());
    for (size_t k = 0; k < lin.epochs.size(); ++k) {
      const LinearizedEpoch& ep = lin.epochs[k];
      epochs[k].t_ns = ep.t_ns;
      epochs[k].has_measurement = ep.has_measurement;
      epochs[k].z = ep.z;
      epochs[k].R = ep.R;
      epochs[k].heading_rad = HeadingOf(ep.C_n_b);
    }
    const TimeNs t0_ns = lin.t0_ns;
    if (o.process_noise != SmootherProcessNoise::kZero) lin.Release();
    if (!guess.empty()) {
      bs.SetStartingPoint(guess0, guess);
      std::vector<ErrVec>().swap(guess);
    }
    last_report = bs.Solve();
    build_s += last_report.build_s;
    solve_s += last_report.solve_s;
    // Convergence of the Gauss-Newton step [e_0; c]: drift update below the tolerance, or the
    // whole step below a fraction of its own uncertainty (a weakly determined direction may
    // keep moving by much more than the tolerance while staying well inside its sigma).
    const ErrVec x_gn = bs.Initial();
    last_step_deg_h = x_gn.segment<3>(kDriftX).cwiseAbs().maxCoeff() * kToDegH;
    double step_sigma = kNaN;
    bool converged = last_step_deg_h < o.drift_tolerance_deg_per_h;
    Eigen::MatrixXd M_it;
    // The step's sigma needs the marginal information: skip it on a first step that is far
    // above the tolerance (it is hundreds of sigmas in every flight seen so far).
    const bool want_sigma = it > 1 || last_step_deg_h < 100.0 * o.drift_tolerance_deg_per_h;
    if (!converged && o.step_tolerance_sigma > 0.0 && want_sigma) {
      t0 = Clock::now();
      M_it = bs.MarginalInformation();
      info_s += Seconds(t0);
      if (M_it.allFinite()) {
        step_sigma = std::sqrt(std::max(0.0, x_gn.dot(M_it * x_gn)));
        converged = step_sigma < o.step_tolerance_sigma;
      }
    }
    // Trust region: a step leaving the linearisation's domain is re-solved with damping.
    const double max_att_rad = units::DegToRad(o.max_attitude_step_deg);
    bool damped = false;
    const double s0 = x_gn.segment<3>(kPhiE).norm();
    if (!converged && max_att_rad > 0.0 && s0 > max_att_rad) {
      // A damping prior of weight w on the attitude step shortens it to about
      // s(w) = s0 lambda / (lambda + w), lambda the data's information along it. Try
      // w1 = 1 / max^2, estimate lambda from s(w1), and re-solve with the w that gives
      // s = max: a step of the trust region's length, not a prior-shrunk crawl.
      const double w1 = 1.0 / (max_att_rad * max_att_rad);
      bs.SetAttitudeStepDamping(max_att_rad);
      last_report = bs.Solve();
      solve_s += last_report.solve_s;
      const double s1 = bs.Initial().segment<3>(kPhiE).norm();
      if (s1 > 0.0 && s1 < 0.9 * max_att_rad) {
        const double lambda = w1 * s1 / (s0 - s1);
        const double w = lambda * (s0 / max_att_rad - 1.0);
        if (w > 0.0 && w < w1) {
          bs.SetAttitudeStepDamping(1.0 / std::sqrt(w));
          last_report = bs.Solve();
          solve_s += last_report.solve_s;
        }
      }
      damped = true;
      ++damped_steps;
    }
    const Eigen::VectorXd dc = bs.Constants();
    const ErrVec x0 = bs.Initial();
    diag.figures.emplace_back("drift_update_" + std::to_string(it) + "_deg_per_h", last_step_deg_h);
    if (std::isfinite(step_sigma))
      diag.figures.emplace_back("step_sigma_" + std::to_string(it), step_sigma);
    run.iterations = it;
    last_step_sigma = step_sigma;
    diag.figures.emplace_back("attitude_step_" + std::to_string(it) + "_deg",
                              units::RadToDeg(x0.segment<3>(kPhiE).norm()));
    if (damped) diag.figures.emplace_back("damped_" + std::to_string(it), 1.0);
    run.converged = converged;
    const bool last = converged || it == o.max_iterations;
    if (last && damped) bs.SetAttitudeStepDamping(0.0);  // the covariance is the model's only

    if (last) {
      if (o.covariance == SmootherCovariance::kCeres) {
        t0 = Clock::now();
        cov = bs.Covariance();
        cov_s = Seconds(t0);
      }
      if (M_it.size() > 0 && !damped) {
        M = M_it;
      } else {
        t0 = Clock::now();
        M = bs.MarginalInformation();
        info_s += Seconds(t0);
      }
      for (size_t k = 0; k < epochs.size(); ++k) epochs[k].e = bs.States()[k].head<5>();
      run.epochs = std::move(epochs);
      run.t0_ns = t0_ns;
      run.last_initial = x0;
      run.applied_drift_b = drift_b;
      run.applied_accel_bias_b = bias_b;
      run.applied_initial = initial;
    }
    drift_b += dc.head<3>();
    if (kc == 5) bias_b.head<2>() += dc.tail<2>();
    initial = CorrectInitial(initial, x0.segment<3>(kPhiE), Vec3(x0(kDVE), x0(kDVN), 0.0));
    accum_e0 += x0.head<5>();
    if (last) break;
    // Relative to the corrected mechanization the errors are the old ones minus the response
    // of the linear model to the correction dx = [e_0; c]: dx_k = A_k dx_k-1.
    guess0 = ErrVec::Zero(n);
    guess = bs.States();
    const std::vector<ErrVec> response = bs.Propagate(x0);
    for (size_t k = 0; k < guess.size(); ++k) guess[k] -= response[k];
  }
  run.drift_b = drift_b;
  run.accel_bias_b = bias_b;
  run.initial = initial;

  // --- uncertainty and observability ---
  // Drift information: e_0 (and the accelerometer biases) marginalised out of M.
  Eigen::Matrix3d info = Eigen::Matrix3d::Constant(kNaN);
  Eigen::MatrixXd cov_elim = Eigen::MatrixXd::Constant(kc, kc, kNaN);
  if (M.allFinite()) {
    const Eigen::LDLT<Eigen::Matrix<double, 5, 5>> l0(M.topLeftCorner<5, 5>());
    if (l0.info() == Eigen::Success && (l0.vectorD().array() > 0.0).all()) {
      const Eigen::MatrixXd M_0c = M.topRightCorner(5, kc);
      const Eigen::MatrixXd S = M.bottomRightCorner(kc, kc) - M_0c.transpose() * l0.solve(M_0c);
      info = DriftBlockInformation(0.5 * (S + S.transpose()));
      const Eigen::LDLT<Eigen::MatrixXd> ls(S);
      if (ls.info() == Eigen::Success && (ls.vectorD().array() > 0.0).all())
        cov_elim = ls.solve(Eigen::MatrixXd::Identity(kc, kc));
    }
  }
  run.covariance_c_elimination = cov_elim;
  Eigen::Matrix3d info_prior = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i)
    if (prior0.sigma(kDriftX + i) > 0.0)
      info_prior(i, i) = 1.0 / (prior0.sigma(kDriftX + i) * prior0.sigma(kDriftX + i));
  std::vector<TimeNs> t_ns;
  std::vector<double> heading;
  t_ns.reserve(run.epochs.size());
  heading.reserve(run.epochs.size());
  for (const SmoothedEpoch& ep : run.epochs) {
    t_ns.push_back(ep.t_ns);
    heading.push_back(ep.heading_rad);
  }
  run.observability =
      AnalyseDriftObservability(info, info_prior, MeasureExcitation(flight, t_ns, heading));
  const DriftObservability& obs = run.observability;

  const bool elim_ok = cov_elim.allFinite() && (cov_elim.diagonal().array() > 0.0).all();
  if (o.covariance == SmootherCovariance::kElimination) {
    cov.ok = elim_ok;
    cov.cc = cov_elim;
    if (!elim_ok) cov.message = "the drift information is singular: no covariance";
  } else if (!cov.ok && elim_ok) {
    diag.notes.push_back(cov.message +
                         "; the sigmas come from the block elimination of J^T J instead");
    cov.cc = cov_elim;
    cov.ok = true;
  }
  run.covariance_c = cov.cc;
  est.drift_b = drift_b;
  est.sigma_b = cov.ok ? Vec3(cov.cc.diagonal().head<3>().cwiseSqrt()) : Vec3::Constant(kNaN);
  Vec3 undetermined = Vec3::Zero();  // share of each axis in the undetermined directions
  for (const DriftDirection& d : obs.directions)
    if (d.numerically_singular) undetermined += d.axis_b.cwiseAbs2();
  for (int i = 0; i < 3; ++i) {
    if (undetermined(i) > 0.01) {
      est.drift_b(i) = kNaN;
      est.sigma_b(i) = kNaN;
    }
  }
  est.has_initial_error = true;
  est.initial_phi_n = accum_e0.segment<3>(kPhiE);
  est.initial_dv_n = Vec3(accum_e0(kDVE), accum_e0(kDVN), 0.0);

  // --- residuals along the flight ---
  const std::vector<SmoothedEpoch>& epochs = run.epochs;
  const bool robust = o.robust_loss != SmootherRobustLoss::kNone;
  diag.gnss_epochs = static_cast<long>(flight.gnss.size());
  for (const SmoothedEpoch& ep : epochs) {
    if (!ep.has_measurement) continue;
    InnovationSample s;
    s.t_ns = ep.t_ns;
    const Eigen::Vector2d r = ep.z - ep.e.head<2>();
    s.innov_e_mps = r.x();
    s.innov_n_mps = r.y();
    s.nis = r.dot(ep.R.ldlt().solve(r));  // post-fit, so smaller than a filter's NIS
    s.used = !robust || std::sqrt(s.nis) <= o.robust_loss_scale;
    if (s.used)
      ++diag.updates;
    else
      ++diag.rejected;
    diag.innovations.push_back(s);
  }
  // A fit that down-weights most of the GNSS epochs has left the data: the iteration diverged
  // (a large bias the single shooting could not follow), and its drift is no estimate.
  const long offered = diag.updates + diag.rejected;
  if (robust && offered > 0 && diag.rejected > offered / 2) {
    diag.notes.push_back(
        Format("The fit down-weights %.0f of %.0f GNSS epochs (robust loss): it has "
               "left the data (diverged), no estimate. The drift it stopped at "
               "was %.0f / %.0f / %.0f deg/h.",
               static_cast<double>(diag.rejected), static_cast<double>(offered),
               units::RadPerSecToDegPerHour(est.drift_b.x()),
               units::RadPerSecToDegPerHour(est.drift_b.y()),
               units::RadPerSecToDegPerHour(est.drift_b.z())));
    est.drift_b = est.sigma_b = Vec3::Constant(kNaN);
    run.converged = false;
    diag.figures.emplace_back("diverged", 1.0);
  } else if (!run.converged && !(last_step_sigma < kUnsettledStepSigma)) {
    // An iteration that stopped while its step was still larger than the uncertainty it
    // claims has not found a solution: the drift it stopped at is no estimate (on the X-8 log
    // it stopped 200 deg/h from the filter with a sigma of 1 deg/h, still moving by 7).
    const std::string step =
        std::isfinite(last_step_sigma)
            ? Format("its last step was %.2g times its own sigma", last_step_sigma)
            : std::string("its last step could not be weighed against its sigma");
    diag.notes.push_back(Format(
        "The iteration did not settle: %s (drift update %.3g deg/h), no estimate. The drift it "
        "stopped at was %.0f / %.0f / %.0f deg/h.",
        step.c_str(), last_step_deg_h, units::RadPerSecToDegPerHour(est.drift_b.x()),
        units::RadPerSecToDegPerHour(est.drift_b.y()),
        units::RadPerSecToDegPerHour(est.drift_b.z())));
    est.drift_b = est.sigma_b = Vec3::Constant(kNaN);
    diag.figures.emplace_back("diverged", 1.0);
  }

  // --- history: the constant estimate, at most once a second ---
  DriftHistorySample h;
  h.drift_b = est.drift_b;
  h.sigma_b = est.sigma_b;
  h.t_ns = flight.initial.t_ns;
  est.history.push_back(h);
  for (const SmoothedEpoch& ep : epochs) {
    if (DtSeconds(est.history.back().t_ns, ep.t_ns) < 1.0 - 1e-9 && &ep != &epochs.back()) continue;
    h.t_ns = ep.t_ns;
    est.history.push_back(h);
  }

  // --- figures ---
  auto fig = [&](const std::string& k, double v) { diag.figures.emplace_back(k, v); };
  fig("iterations", run.iterations);
  fig("converged", run.converged ? 1.0 : 0.0);
  fig("damped_steps", damped_steps);
  fig("last_drift_update_deg_per_h", last_step_deg_h);
  fig("epochs", static_cast<double>(epochs.size()));
  fig("parameters", static_cast<double>(last_report.parameters));
  fig("residual_blocks", static_cast<double>(last_report.residual_blocks));
  fig("ceres_iterations_last", last_report.ceres_iterations);
  fig("final_cost", last_report.final_cost);
  fig("rank_deficient", obs.rank_deficient ? 1.0 : 0.0);
  fig("covariance_ok", cov.ok ? 1.0 : 0.0);
  for (int i = 0; i < 3; ++i) {
    fig("direction_" + std::to_string(i + 1) + "_sigma_deg_per_h",
        obs.directions[i].sigma_radps * kToDegH);
  }
  fig("initial_phi_e_deg", units::RadToDeg(accum_e0(kPhiE)));
  fig("initial_phi_n_deg", units::RadToDeg(accum_e0(kPhiN)));
  fig("initial_phi_u_deg", units::RadToDeg(accum_e0(kPhiU)));
  fig("initial_dv_e_mps", accum_e0(kDVE));
  fig("initial_dv_n_mps", accum_e0(kDVN));
  if (kc == 5) {
    fig("accel_bias_x_mps2", bias_b.x());
    fig("accel_bias_y_mps2", bias_b.y());
    if (cov.ok) {
      fig("accel_bias_x_sigma_mps2", std::sqrt(cov.cc(3, 3)));
      fig("accel_bias_y_sigma_mps2", std::sqrt(cov.cc(4, 4)));
    }
  }
  fig("linearize_s", linearize_s);
  fig("build_s", build_s);
  fig("solve_s", solve_s);
  fig("covariance_s", cov_s);
  fig("information_s", info_s);

  // --- words ---
  const Vec3 d = est.drift_b * kToDegH, s = est.sigma_b * kToDegH;
  std::string& sum = est.summary;
  sum = o.process_noise == SmootherProcessNoise::kZero
            ? "smoother: batch least squares, Q = 0 (initial errors and constant drifts fitted to "
              "all velocity mismatches)"
            : Format(
                  "smoother: batch least squares over %.0f epochs, Q from ARW %.4g deg/sqrt(h) "
                  "and VRW %.4g m/s/sqrt(h)",
                  static_cast<double>(epochs.size()), o.arw_deg_per_sqrt_h, o.vrw_mps_per_sqrt_h);
  if (robust) {
    sum += o.robust_loss == SmootherRobustLoss::kHuber ? ", Huber" : ", Cauchy";
    sum += Format(" loss at %.3g sigma.\n", o.robust_loss_scale);
  } else {
    sum += ", no robust loss.\n";
  }
  sum += Format("drift [deg/h]: x %.4f +/- %.4f, y %.4f +/- %.4f, z %.4f +/- %.4f\n", d.x(), s.x(),
                d.y(), s.y(), d.z(), s.z());
  sum += run.converged
             ? Format("converged in %d relinearisation(s), last drift update %.2g deg/h\n",
                      run.iterations, last_step_deg_h)
             : Format(
                   "NOT converged after %d relinearisations (last drift update %.2g deg/h > "
                   "%.2g)\n",
                   run.iterations, last_step_deg_h, o.drift_tolerance_deg_per_h);
  sum += Format("GNSS epochs: %.0f used, %.0f down-weighted by the robust loss\n",
                static_cast<double>(diag.updates), static_cast<double>(diag.rejected));
  if (!cov.ok) diag.notes.push_back(cov.message);
  diag.figures.emplace_back("covariance_from_ceres",
                            o.covariance == SmootherCovariance::kCeres ? 1.0 : 0.0);
  if (o.process_noise == SmootherProcessNoise::kZero) {
    diag.notes.push_back(
        "Q = 0: the heading random walk from the gyro noise is not in this model, so the z "
        "sigma is optimistic and z can be off by many sigmas (docs/design.md section 5.3); use "
        "process_noise: from_imu for honest sigmas.");
  }
  if (!run.converged) {
    diag.notes.push_back(Format(
        "The iteration did not converge: the last drift update was %.3g deg/h (tolerance %.3g).",
        last_step_deg_h, o.drift_tolerance_deg_per_h));
  }
  for (const std::string& line : obs.lines) diag.notes.push_back(line);
  for (const std::string& line : diag.notes) sum += line + "\n";
  est.wall_s = Seconds(t_start);
  return run;
}

DriftEstimate SmootherEstimator::Run(const Flight& flight) {
  if (sigma_checks_) return RunSmoother(flight, options_).estimate;
  SmootherOptions o = options_;
  o.constancy_check = SmootherConstancyCheck::kOff;
  return RunSmoother(flight, o).estimate;
}

}  // namespace driftlab::solvers
