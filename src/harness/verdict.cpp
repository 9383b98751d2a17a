#include "driftlab/harness/verdict.h"

#include <cmath>
#include <cstdio>

#include "driftlab/core/format.h"
#include "driftlab/core/units.h"

namespace driftlab {
namespace {

double Figure(const DriftEstimate& e, const std::string& key) {
  for (const auto& [k, v] : e.diagnostics.figures)
    if (k == key) return v;
  return kNaN;
}

bool Contains(const std::string& s, const char* what) { return s.find(what) != std::string::npos; }

/// The method found the drift moving along the flight on axis i (the smoother's halves
/// disagree): its sigma carries that, which interleaved held-out folds cannot see (each fold
/// keeps three quarters of every part of the flight), so a small fold spread is no sign of a
/// conservative sigma.
bool SaysDriftMoves(const DriftEstimate& e, int i) {
  const std::string key = Format("axis %c: the two halves of the flight disagree", "xyz"[i]);
  for (const std::string& n : e.diagnostics.notes)
    if (Contains(n, key.c_str())) return true;
  return false;
}

}  // namespace

const char* VerdictName(VerdictLevel level) {
  switch (level) {
    case VerdictLevel::kOk:
      return "ok";
    case VerdictLevel::kDoubtful:
      return "doubtful";
    case VerdictLevel::kFailed:
      return "failed";
  }
  return "failed";
}

Verdict JudgeEstimate(const DriftEstimate& e, const Flight& flight, const HeldOutRow* heldout,
                      const HeldOutRow* raw) {
  Verdict v;
  auto doubt = [&v](const std::string& why) {
    if (v.level == VerdictLevel::kOk) v.level = VerdictLevel::kDoubtful;
    v.reasons.push_back(why);
  };
  const bool any_axis =
      std::isfinite(e.drift_b.x()) || std::isfinite(e.drift_b.y()) || std::isfinite(e.drift_b.z());
  if (!any_axis || Figure(e, "diverged") == 1.0) {
    v.level = VerdictLevel::kFailed;
    for (const std::string& n : e.diagnostics.notes)
      if (Contains(n, "no estimate") || Contains(n, "diverged")) {
        v.reasons.push_back(n);
        break;
      }
    if (v.reasons.empty()) v.reasons.push_back("no axis has an estimate");
    return v;
  }
  const std::string& m = e.method;

  // The GNSS statistics of the method itself.
  const EstimatorDiagnostics& d = e.diagnostics;
  double nis_sum = 0.0;
  long nis_n = 0;
  for (const InnovationSample& s : d.innovations)
    if (s.used && std::isfinite(s.nis)) {
      nis_sum += s.nis;
      ++nis_n;
    }
  if (nis_n >= 10 && nis_sum / static_cast<double>(nis_n) > kVerdictMaxMeanNis)
    doubt(
        Format("mean GNSS NIS %.1f over %ld epochs, 2 expected: the GNSS sigma or the error "
               "model does not fit the data",
               nis_sum / static_cast<double>(nis_n), nis_n));
  // The compensation loop "rejects" the epochs of manoeuvres by design: not a quality figure.
  if (m != "compensation" && d.gnss_epochs > 0 &&
      static_cast<double>(d.rejected) > kVerdictMaxRejectedFraction * d.gnss_epochs)
    doubt(Format("%ld of %ld GNSS epochs rejected or down-weighted", d.rejected, d.gnss_epochs));
  const double lockouts = Figure(e, "gate_lockout_updates");
  if (lockouts > 0.0)
    doubt(
        Format("the filter lost the GNSS (gate lock-out) and was re-opened %.0f times", lockouts));
  // The compensation loop cannot see the heading error, which biases its x/y estimate
  // (Omega cos(lat) Phi_U on the east channel): doubtful when that bias, at the flight model's
  // priors, exceeds the noise sigma it reports.
  for (int i = 0; i < 2; ++i) {
    const double h = Figure(e, std::string("heading_sigma_") + "xy"[i] + "_deg_per_h");
    const double s = e.sigma_b(i) * units::kRadPerSecToDegPerHour;
    if (std::isfinite(h) && std::isfinite(s) && h > s)
      doubt(
          Format("axis %c: the heading error the loop cannot see may bias it by %.3g deg/h "
                 "(1 sigma, from the flight model's heading and z-drift priors), more than its "
                 "noise sigma of %.3g deg/h",
                 "xy"[i], h, s));
  }
  for (const std::string& n : d.notes)
    if (Contains(n, "disagree") || Contains(n, "local minimum") || Contains(n, "not converge"))
      doubt(n);

  const double prior = flight.model.drift_sigma_deg_per_h * units::kDegPerHourToRadPerSec;
  for (int i = 0; i < 3; ++i)
    if (std::isfinite(e.drift_b(i)) && prior > 0.0 &&
        std::abs(e.drift_b(i)) > kVerdictMaxPriorSigmas * prior)
      doubt(
          Format("axis %c: %.0f deg/h is beyond %.0f sigma of the flight model's drift prior "
                 "(%.3g deg/h): check imu.grade / imu.drift_sigma_deg_per_h",
                 "xyz"[i], e.drift_b(i) * units::kRadPerSecToDegPerHour, kVerdictMaxPriorSigmas,
                 flight.model.drift_sigma_deg_per_h));

  if (heldout) {
    int failed_folds = 0;
    for (const std::string& f : heldout->fold_failure) failed_folds += f.empty() ? 0 : 1;
    // Most folds without an estimate: the full-flight number does not hold on this flight.
    if (2 * failed_folds > static_cast<int>(heldout->fold_failure.size())) {
      v.level = VerdictLevel::kFailed;
      v.reasons.insert(v.reasons.begin(),
                       Format("no estimate on %d of %zu held-out folds: the full-flight number "
                              "does not hold up without a quarter of the GNSS",
                              failed_folds, heldout->fold_failure.size()));
      return v;
    }
    if (failed_folds > 0)
      doubt(Format("no estimate on %d of %zu held-out folds", failed_folds,
                   heldout->fold_failure.size()));
    // A correction that predicts the withheld GNSS significantly worse than none at all.
    if (raw && raw != heldout) {
      const PairedComparison p = ComparePaired(*heldout, *raw);
      if (p.significantly_worse) {
        v.level = VerdictLevel::kFailed;
        v.reasons.insert(v.reasons.begin(),
                         Format("predicts the withheld GNSS velocity significantly worse than the "
                                "raw gyros (%.3g against %.3g m/s RMS, paired t %.1f over %d "
                                "blocks): the correction makes the inertial system worse",
                                heldout->rms_h_mps, raw->rms_h_mps, p.t, p.blocks));
        return v;
      }
    }
    // Static uses no GNSS: its folds all give the same value, there is no spread to compare.
    if (m != "static" && failed_folds == 0) {
      for (int i = 0; i < 3; ++i) {
        const double s = e.sigma_b(i), j = heldout->jackknife_sigma_b(i);
        if (!std::isfinite(s) || !std::isfinite(j) || !(s > 0.0)) continue;
        const double k = units::kRadPerSecToDegPerHour;
        if (j > kVerdictSigmaSpreadRatio * s) {
          v.sigma_b(i) = j;
          doubt(
              Format("axis %c: sigma %.3g deg/h, but the held-out folds spread by %.3g deg/h "
                     "(jackknife): the data contradict the sigma, and the spread is reported "
                     "as its sigma",
                     "xyz"[i], s * k, j * k));
        } else if (j < s / kVerdictSigmaSpreadRatio && !SaysDriftMoves(e, i))
          doubt(Format(
              "axis %c: sigma %.3g deg/h is more than %.0fx the held-out fold spread "
              "of %.3g deg/h (jackknife over %zu folds): the sigma is conservative, or "
              "the folds agree by chance",
              "xyz"[i], s * k, kVerdictSigmaSpreadRatio, j * k, heldout -> fold_failure.size()));
      }
    }
    if (raw && raw != heldout && std::isfinite(heldout->rms_h_mps) &&
        std::isfinite(raw->rms_h_mps) && heldout->rms_h_mps > raw->rms_h_mps)
      doubt(
          Format("predicts the withheld GNSS velocity worse than the raw gyros (%.3g against "
                 "%.3g m/s RMS)",
                 heldout->rms_h_mps, raw->rms_h_mps));
  }
  return v;
}

}  // namespace driftlab
