#include "driftlab/harness/compare.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "driftlab/core/units.h"

namespace driftlab {

const std::vector<std::string>& MethodNames() {
  static const std::vector<std::string> names = {"kalman", "kalman_rts", "compensation", "smoother",
                                                 "static"};
  return names;
}

double TransientTimeS(const std::vector<DriftHistorySample>& history, TimeNs t0_ns,
                      const Vec3& reference_b, const Vec3& sigma_final_b, double band_floor) {
  if (history.empty()) return kNaN;
  Vec3 band;
  for (int i = 0; i < 3; ++i)
    band(i) =
        std::isfinite(sigma_final_b(i)) ? std::max(2.0 * sigma_final_b(i), band_floor) : band_floor;
  // The last sample outside the band; the transient ends at the next one.
  long last_out = -1;
  bool any = false;
  for (size_t k = 0; k < history.size(); ++k) {
    for (int i = 0; i < 3; ++i) {
      const double d = history[k].drift_b(i);
      if (!std::isfinite(d) || !std::isfinite(reference_b(i))) continue;
      any = true;
      if (std::abs(d - reference_b(i)) > band(i)) last_out = static_cast<long>(k);
    }
  }
  if (!any) return kNaN;
  if (last_out < 0) return DtSeconds(t0_ns, history.front().t_ns);
  if (last_out + 1 >= static_cast<long>(history.size()))
    return DtSeconds(t0_ns, history.back().t_ns);
  return DtSeconds(t0_ns, history[last_out + 1].t_ns);
}

ComparisonResult RunComparison(const Flight& flight,
                               const std::vector<std::unique_ptr<DriftEstimator>>& estimators,
                               const CompareOptions& options, const ProgressFn& progress) {
  const auto t_start = std::chrono::steady_clock::now();
  const int steps = 1 + 2 * static_cast<int>(estimators.size());
  int step = 0;
  auto report = [&](const std::string& what) {
    if (progress) progress(what, ++step, steps);
  };

  ComparisonResult out;
  report("free-inertial run with raw gyros");
  out.before = RunFreeInertial(flight, Vec3::Zero(), /*keep_nav=*/false);

  const double band_floor = options.transient_band_deg_per_h * units::kDegPerHourToRadPerSec;
  for (const auto& est : estimators) {
    MethodComparison m;
    report(est->name() + ": estimating");
    const auto t0 = std::chrono::steady_clock::now();
    m.estimate = est->Run(flight);
    m.estimate.method = est->name();
    const std::string failure = NumericalFailure(m.estimate);
    if (!failure.empty())
      throw std::runtime_error(est->name() + ": " + failure + "; nothing was written");
    m.estimate.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    report(est->name() + ": free-inertial re-run with the corrected gyros");
    Vec3 correction = m.estimate.drift_b;
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(correction(i)))
        correction(i) = 0.0;  // an axis not estimated is left as is
    m.after = RunFreeInertial(flight, correction, /*keep_nav=*/false);

    if (flight.truth_drift_b) m.error_b = m.estimate.drift_b - *flight.truth_drift_b;
    const Vec3 reference = flight.truth_drift_b ? *flight.truth_drift_b : m.estimate.drift_b;
    m.transient_s = TransientTimeS(m.estimate.history, flight.initial.t_ns, reference,
                                   m.estimate.sigma_b, band_floor);
    out.methods.push_back(std::move(m));
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return out;
}

}  // namespace driftlab
