#include "driftlab/harness/gnss_latency.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "driftlab/estimators/kalman_track.h"

namespace driftlab {
namespace {

/// J(tau): the sum of the capped NIS of the closed-loop filter over the GNSS epochs, and their
/// count (used or not).
struct Cost {
  double j = 0.0;
  long epochs = 0;
};

Cost CostAt(const Flight& base, const std::vector<GnssSample>& all, const KalmanOptions& o,
            double latency_s) {
  Flight f = base;
  ApplyGnssLatency(&f, all, latency_s);
  const KalmanTrack tr = RunKalmanClosedLoop(f, o, false);
  const double cap = std::isfinite(o.GateChi2()) ? o.GateChi2() : 25.0;
  Cost c;
  for (const InnovationSample& in : tr.innovations) {
    if (!std::isfinite(in.nis)) continue;
    c.j += std::min(in.nis, cap);
    ++c.epochs;
  }
  return c;
}

}  // namespace

void ApplyGnssLatency(Flight* flight, const std::vector<GnssSample>& all_gnss, double latency_s) {
  flight->gnss.clear();
  const TimeNs t0 = flight->initial.t_ns, t1 = flight->imu.empty() ? t0 : flight->imu.back().t_ns;
  const TimeNs shift = SecondsToNs(latency_s);
  for (GnssSample g : all_gnss) {
    g.t_ns = g.t_log_ns - shift;
    if (g.t_ns > t0 && g.t_ns <= t1) flight->gnss.push_back(g);
  }
  std::stable_sort(flight->gnss.begin(), flight->gnss.end(),
                   [](const GnssSample& a, const GnssSample& b) { return a.t_ns < b.t_ns; });
  flight->gnss_latency_s = latency_s;
}

LatencyEstimate EstimateGnssLatency(const Flight& flight, const std::vector<GnssSample>& all_gnss,
                                    const KalmanOptions& kalman) {
  LatencyEstimate out;
  KalmanOptions o = kalman;
  o.mode = KalmanMode::kClosedLoop;
  // Coarse grid: 0.1 s steps over the range. J per epoch, so that epochs entering or leaving the
  // span at the ends do not tilt it.
  std::vector<double> taus, js;
  double best_j = std::numeric_limits<double>::infinity(), best_tau = 0.0;
  for (double tau = kLatencyMinS; tau <= kLatencyMaxS + 1e-9; tau += 0.1) {
    const Cost c = CostAt(flight, all_gnss, o, tau);
    ++out.runs;
    if (c.epochs == 0) continue;
    const double j = c.j / c.epochs;
    if (std::abs(tau) < 1e-9) out.nis_mean_at_zero = j;
    if (j < best_j) best_j = j, best_tau = tau;
  }
  if (!std::isfinite(best_j)) {
    out.reason = "no GNSS epoch inside the flight at any latency";
    return out;
  }
  if (best_tau <= kLatencyMinS + 1e-9 || best_tau >= kLatencyMaxS - 1e-9) {
    out.reason = "the best latency is at the end of the search range [" +
                 std::to_string(kLatencyMinS) + ", " + std::to_string(kLatencyMaxS) + "] s";
    return out;
  }
  // Fine grid around the coarse minimum; the parabola through it in whole-flight units (J, not
  // per epoch): -2 log L = J, so sigma^2 = 2 / J''.
  const int n_fine = 11;
  Eigen::MatrixXd A(n_fine, 3);
  Eigen::VectorXd b(n_fine);
  long epochs = 0;
  for (int i = 0; i < n_fine; ++i) {
    const double tau = best_tau - 0.1 + 0.2 * i / (n_fine - 1);
    const Cost c = CostAt(flight, all_gnss, o, tau);
    ++out.runs;
    epochs = std::max(epochs, c.epochs);
    A(i, 0) = (tau - best_tau) * (tau - best_tau);
    A(i, 1) = tau - best_tau;
    A(i, 2) = 1.0;
    b(i) = c.j;
  }
  const Eigen::Vector3d p = A.colPivHouseholderQr().solve(b);
  if (!(p(0) > 0.0)) {
    out.reason = "the filter's innovations do not depend on the latency (no acceleration?)";
    return out;
  }
  const double tau_hat = best_tau - p(1) / (2.0 * p(0));
  if (std::abs(tau_hat - best_tau) > 0.1) {
    out.reason = "the cost has no clear minimum near " + std::to_string(best_tau) + " s";
    return out;
  }
  out.ok = true;
  out.latency_s = tau_hat;
  const Cost at = CostAt(flight, all_gnss, o, tau_hat);
  ++out.runs;
  out.nis_mean_at_estimate = at.epochs > 0 ? at.j / at.epochs : 0.0;
  // -2 log L = J holds when the GNSS sigma is right (mean NIS 2); a larger mean NIS says the
  // innovations are wider than the filter thinks: scale the sigma as a variance factor would.
  const double variance_factor = std::max(1.0, out.nis_mean_at_estimate / 2.0);
  out.sigma_s = std::sqrt(variance_factor / p(0));
  return out;
}

}  // namespace driftlab
