#include "driftlab/solvers/drift_constancy.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <string>

#include "driftlab/core/flight_span.h"
#include "driftlab/core/format.h"
#include "driftlab/core/units.h"
#include "driftlab/estimators/random_effects.h"
#include "driftlab/solvers/factor_graph_smoother.h"

namespace driftlab::solvers {

namespace {

/// The shortest half worth solving: fewer GNSS epochs or seconds than this determine little.
constexpr size_t kMinHalfEpochs = 30;
constexpr double kMinHalfS = 60.0;

double DegH(double rad_s) { return rad_s * units::kRadPerSecToDegPerHour; }

/// A half's estimate, or why there is none.
struct Half {
  Vec3 drift_b = Vec3::Constant(kNaN), sigma_b = Vec3::Constant(kNaN);
  std::string failure;
};

Half SolveHalf(const Flight& half, const SmootherOptions& o) {
  Half h;
  try {
    const SmootherRun r = RunFactorGraphSmoother(half, o);
    h.drift_b = r.estimate.drift_b;
    h.sigma_b = r.estimate.sigma_b;
    if (!r.converged) h.failure = "it did not converge";
  } catch (const std::exception& e) {
    h.failure = e.what();
  }
  return h;
}

}  // namespace

void CheckDriftConstancy(const Flight& flight, const SmootherOptions& o, SmootherRun* run) {
  const auto t_start = std::chrono::steady_clock::now();
  DriftEstimate& est = run->estimate;
  EstimatorDiagnostics& diag = est.diagnostics;
  auto fig = [&](const std::string& k, double v) { diag.figures.emplace_back(k, v); };
  auto say = [&](const std::string& line) {
    diag.notes.push_back(line);
    est.summary += line + "\n";
  };
  const bool any_axis = est.drift_b.array().isFinite().any();
  if (!run->converged || !any_axis || run->nodes.size() < 4 || flight.gnss.size() < 2) {
    fig("constancy_checked", 0.0);
    return;  // no estimate to check
  }

  // The node nearest the middle of the GNSS span splits the flight.
  const TimeNs t_mid =
      flight.gnss.front().t_ns + (flight.gnss.back().t_ns - flight.gnss.front().t_ns) / 2;
  size_t k = 1;
  for (size_t i = 1; i + 1 < run->nodes.size(); ++i)
    if (std::llabs(run->nodes[i].t_ns - t_mid) < std::llabs(run->nodes[k].t_ns - t_mid)) k = i;
  const NavState& split = run->nodes[k];
  const TimeNs t_end = flight.imu.back().t_ns;
  const auto epochs_in = [&](TimeNs a, TimeNs b) {
    return static_cast<size_t>(
        std::count_if(flight.gnss.begin(), flight.gnss.end(),
                      [&](const GnssSample& g) { return g.t_ns > a && g.t_ns <= b; }));
  };
  const double split_s = DtSeconds(flight.initial.t_ns, split.t_ns);
  if (epochs_in(flight.initial.t_ns, split.t_ns) < kMinHalfEpochs ||
      epochs_in(split.t_ns, t_end) < kMinHalfEpochs || split_s < kMinHalfS ||
      DtSeconds(split.t_ns, t_end) < kMinHalfS) {
    fig("constancy_checked", 0.0);
    say(
        Format("drift-constancy check: not made, the flight is too short to halve (at least %.0f "
               "s and %zu GNSS epochs a half)",
               kMinHalfS, kMinHalfEpochs));
    return;
  }

  Half h[2];
  h[0] = SolveHalf(FlightSpan(flight, flight.initial, split.t_ns), o);
  h[1] = SolveHalf(FlightSpan(flight, split, t_end), o);
  fig("constancy_split_s", split_s);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) {
      const std::string p = "constancy_half_" + std::to_string(j + 1) + "_";
      fig(p + "drift_" + "xyz"[i] + "_deg_per_h", DegH(h[j].drift_b(i)));
      fig(p + "sigma_" + "xyz"[i] + "_deg_per_h", DegH(h[j].sigma_b(i)));
    }
  for (int j = 0; j < 2; ++j)
    if (!h[j].failure.empty()) {
      fig("constancy_checked", 0.0);
      say(Format(
          "drift-constancy check: the %s half (%s %.0f s) gave no estimate (%s): whether "
          "the drift is constant over the flight is not checked",
          j == 0 ? "first" : "second", j == 0 ? "to" : "from", split_s, h[j].failure.c_str()));
      return;
    }

  int inconsistent = 0, compared = 0;
  for (int i = 0; i < 3; ++i) {
    const double d1 = h[0].drift_b(i), d2 = h[1].drift_b(i);
    const double v1 = h[0].sigma_b(i) * h[0].sigma_b(i), v2 = h[1].sigma_b(i) * h[1].sigma_b(i);
    const double s = est.sigma_b(i);
    if (!std::isfinite(d1 + d2 + v1 + v2 + s) || !(v1 > 0.0 && v2 > 0.0)) continue;
    ++compared;
    const RandomEffects r = CombineRandomEffects({d1, d2}, {h[0].sigma_b(i), h[1].sigma_b(i)});
    const double chi2 = r.chi2, tau2 = r.tau2;
    fig(std::string("constancy_chi2_") + "xyz"[i], chi2);
    if (!r.inconsistent) continue;
    ++inconsistent;
    const double sigma = std::max(s, r.sigma);
    const double scale = sigma / s;
    est.sigma_b(i) = sigma;
    for (DriftHistorySample& hs : est.history)
      if (std::isfinite(hs.sigma_b(i))) hs.sigma_b(i) *= scale;
    if (run->covariance_c.rows() > i) {
      run->covariance_c.row(i) *= scale;
      run->covariance_c.col(i) *= scale;
    }
    say(
        Format("warning: axis %c: the two halves of the flight disagree (to %.0f s: %.1f +/- %.1f "
               "deg/h, after: %.1f +/- %.1f deg/h, chi-square %.1f with 1 dof): the drift is not "
               "constant over the flight; the whole-flight value stays, its sigma carries the "
               "between-halves scatter of %.1f deg/h (%.3g -> %.3g deg/h)",
               "xyz"[i], split_s, DegH(d1), DegH(h[0].sigma_b(i)), DegH(d2), DegH(h[1].sigma_b(i)),
               chi2, DegH(std::sqrt(tau2)), DegH(s), DegH(sigma)));
  }
  fig("constancy_inconsistent_axes", inconsistent);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  fig("constancy_check_s", wall);
  est.wall_s += wall;
  fig("constancy_checked", compared > 0 ? 1.0 : 0.0);
  if (compared == 0) {
    say("drift-constancy check: no axis is determined in both halves: not checked");
  } else if (inconsistent == 0) {
    say(Format("drift-constancy check: the two halves (split at %.0f s) agree within their sigmas",
               split_s));
  }
}

}  // namespace driftlab::solvers
