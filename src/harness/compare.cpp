#include "driftlab/harness/compare.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "driftlab/core/units.h"
#include "driftlab/estimators/static_estimator.h"
#include "driftlab/ins/stationary_detector.h"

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
  const bool validate = options.ValidationWanted(flight.truth_drift_b.has_value());
  HeldOutOptions ho;
  ho.block_s = options.heldout_block_s;
  ho.folds = options.heldout_folds;
  ho.burn_in_s = options.heldout_burn_in_s;
  HeldOutPlan plan;
  if (validate) plan = PlanHeldOut(flight, ho);
  const bool folds = validate && plan.unavailable.empty();
  const int steps = 1 + 2 * static_cast<int>(estimators.size()) +
                    (folds ? ho.folds * static_cast<int>(estimators.size()) + 1 : 0);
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

  HeldOutValidation& v = out.validation;
  v.options = ho;
  if (validate && !folds) v.skipped = plan.unavailable;
  if (folds) {
    v.ran = true;
    v.plan = plan;
    // Folds outside, methods inside: one training copy of the flight at a time.
    const size_t n_est = estimators.size();
    std::vector<std::vector<Vec3>> drift(n_est, std::vector<Vec3>(ho.folds, Vec3::Constant(kNaN)));
    std::vector<std::vector<std::string>> failure(n_est, std::vector<std::string>(ho.folds));
    for (auto& e : estimators) e->SetSigmaChecks(false);  // the folds score the drift alone
    for (int f = 0; f < ho.folds; ++f) {
      const Flight training = TrainingFlight(flight, plan, f);
      for (size_t i = 0; i < n_est; ++i) {
        report(estimators[i]->name() + ": held-out fold " + std::to_string(f + 1) + " of " +
               std::to_string(ho.folds));
        const DriftEstimate e = estimators[i]->Run(training);
        const std::string bad = NumericalFailure(e);
        if (!bad.empty() || !HasEstimate(e)) {
          failure[i][f] = bad.empty() ? "no estimate" : bad;
          for (const std::string& n : e.diagnostics.notes)
            if (n.find("no estimate") != std::string::npos) failure[i][f] = n;
        } else {
          drift[i][f] = e.drift_b;
        }
      }
    }
    for (auto& e : estimators) e->SetSigmaChecks(true);
    for (size_t i = 0; i < n_est; ++i) {
      HeldOutRow row = ScoreHeldOut(flight, plan, options.heldout_alignment, estimators[i]->name(),
                                    drift[i], failure[i]);
      row.jackknife_sigma_b = JackknifeSigma(drift[i]);
      v.rows.push_back(std::move(row));
    }
    report("held-out score of the raw gyros, static and onboard values");
    const std::vector<Vec3> zero(ho.folds, Vec3::Zero());
    v.rows.push_back(ScoreHeldOut(flight, plan, options.heldout_alignment, "raw", zero));
    if (!v.Row("static") && !DetectStationarySegments(flight).empty()) {
      const DriftEstimate s = StaticEstimator().Run(flight);
      if (s.drift_b.allFinite())
        v.rows.push_back(ScoreHeldOut(flight, plan, options.heldout_alignment, "static",
                                      std::vector<Vec3>(ho.folds, s.drift_b)));
    }
    // Gyros logged with the onboard biases already subtracted: the raw row is the onboard one.
    if (flight.onboard_gyro_bias && !flight.onboard_gyro_bias->bias_b.empty() &&
        !flight.onboard_gyro_bias->already_subtracted) {
      const OnboardGyroBias& ob = *flight.onboard_gyro_bias;
      size_t k = 0;  // the onboard value at the end of the flight, as in the report
      while (k + 1 < ob.t_ns.size() && ob.t_ns[k + 1] <= flight.imu.back().t_ns) ++k;
      v.rows.push_back(ScoreHeldOut(flight, plan, options.heldout_alignment, "onboard",
                                    std::vector<Vec3>(ho.folds, ob.bias_b[k])));
    }
    CompareWithBest(&v.rows);
  }

  // The verdicts; a failed method reports no number.
  const HeldOutRow* raw = v.Row("raw");
  for (MethodComparison& m : out.methods) {
    m.verdict = JudgeEstimate(m.estimate, flight, v.Row(m.estimate.method), raw);
    // A sigma the held-out folds contradict is not reported: their spread is.
    for (int i = 0; i < 3; ++i)
      if (std::isfinite(m.verdict.sigma_b(i))) m.estimate.sigma_b(i) = m.verdict.sigma_b(i);
    if (m.verdict.level == VerdictLevel::kFailed) {
      m.estimate.drift_b = m.estimate.sigma_b = Vec3::Constant(kNaN);
      if (m.error_b) m.error_b = Vec3::Constant(kNaN);
    }
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return out;
}

}  // namespace driftlab
