#include "driftlab/harness/heldout_validation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "driftlab/core/format.h"
#include "driftlab/estimators/kalman_track.h"

namespace driftlab {
namespace {

/// Withheld epochs enter the re-alignment filter with this velocity sigma: recorded, no weight.
constexpr double kWithheldSigmaMps = 1e6;

}  // namespace

bool HeldOutOptions::Validate(std::string* why) const {
  if (!(block_s > 0.0) || !std::isfinite(block_s)) {
    *why = "compare.heldout_block_s must be > 0";
    return false;
  }
  if (folds < 2 || folds > 100) {
    *why = "compare.heldout_folds must be between 2 and 100";
    return false;
  }
  if (!(burn_in_s >= 0.0) || !std::isfinite(burn_in_s)) {
    *why = "compare.heldout_burn_in_s must be >= 0";
    return false;
  }
  if (min_blocks_per_fold < 1) {
    *why = "the held-out plan needs at least one block per fold";
    return false;
  }
  return true;
}

HeldOutPlan PlanHeldOut(const Flight& flight, const HeldOutOptions& o) {
  HeldOutPlan plan;
  plan.folds = o.folds;
  plan.fold_of_epoch.assign(flight.gnss.size(), -1);
  plan.block_of_epoch.assign(flight.gnss.size(), -1);
  const TimeNs start_ns = flight.initial.t_ns + SecondsToNs(o.burn_in_s);
  const TimeNs block_ns = SecondsToNs(o.block_s);
  int last_block = -1;
  std::vector<int> renumber;  // block index on the time grid -> dense index of non-empty blocks
  for (size_t k = 0; k < flight.gnss.size(); ++k) {
    const TimeNs t = flight.gnss[k].t_ns;
    if (t <= start_ns) continue;
    const int grid = static_cast<int>((t - start_ns - 1) / block_ns);
    if (grid != last_block) {
      renumber.push_back(grid);
      last_block = grid;
    }
    plan.block_of_epoch[k] = static_cast<int>(renumber.size()) - 1;
    plan.fold_of_epoch[k] = grid % o.folds;
  }
  plan.blocks = static_cast<int>(renumber.size());
  std::vector<int> per_fold(o.folds, 0);
  for (int g : renumber) ++per_fold[g % o.folds];
  const int fewest = *std::min_element(per_fold.begin(), per_fold.end());
  if (fewest < o.min_blocks_per_fold) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "the flight has %d blocks of %.0f s with GNSS after a %.0f-s burn-in; %d folds "
                  "need at least %d",
                  plan.blocks, o.block_s, o.burn_in_s, o.folds, o.folds * o.min_blocks_per_fold);
    plan.unavailable = buf;
  }
  return plan;
}

Flight TrainingFlight(const Flight& flight, const HeldOutPlan& plan, int fold) {
  Flight f = flight;
  f.gnss.clear();
  for (size_t k = 0; k < flight.gnss.size(); ++k)
    if (plan.fold_of_epoch[k] != fold) f.gnss.push_back(flight.gnss[k]);
  return f;
}

Flight WithGyroCorrection(const Flight& flight, const Vec3& drift_b) {
  Flight f = flight;
  TimeNs prev = flight.initial.t_ns;
  for (ImuSample& s : f.imu) {
    s.dtheta_b -= drift_b * DtSeconds(prev, s.t_ns);
    prev = s.t_ns;
  }
  return f;
}

Vec3 JackknifeSigma(const std::vector<Vec3>& x) {
  Vec3 out = Vec3::Constant(kNaN);
  const size_t n = x.size();
  if (n < 2) return out;
  for (int i = 0; i < 3; ++i) {
    double mean = 0.0;
    bool finite = true;
    for (const Vec3& v : x) {
      finite = finite && std::isfinite(v(i));
      mean += v(i);
    }
    if (!finite) continue;
    mean /= static_cast<double>(n);
    double ss = 0.0;
    for (const Vec3& v : x) ss += (v(i) - mean) * (v(i) - mean);
    out(i) = std::sqrt(ss * static_cast<double>(n - 1) / static_cast<double>(n));
  }
  return out;
}

HeldOutRow ScoreHeldOut(const Flight& flight, const HeldOutPlan& plan, const KalmanOptions& align,
                        const std::string& name, const std::vector<Vec3>& drift_per_fold_b,
                        const std::vector<std::string>& fold_failure) {
  HeldOutRow row;
  row.name = name;
  row.drift_per_fold_b = drift_per_fold_b;
  row.fold_failure = fold_failure;
  row.fold_failure.resize(plan.folds);
  row.block_mse_m2ps2.assign(plan.blocks, kNaN);
  std::vector<double> block_sum(plan.blocks, 0.0);
  std::vector<long> block_n(plan.blocks, 0);

  KalmanOptions o = align;
  o.mode = KalmanMode::kClosedLoop;
  o.drift_sigma_deg_per_h = 1e-6;  // the drift is the one being scored: frozen
  o.drift_rw_deg_per_h_per_sqrt_h = 0.0;
  o.gnss_sigma_v_mps = 0.0;  // applied below, so that the withheld epochs keep their 1e6

  double sum_e = 0.0, sum_n = 0.0;
  for (int fold = 0; fold < plan.folds; ++fold) {
    if (!row.fold_failure[fold].empty()) continue;
    Vec3 d = drift_per_fold_b[fold];
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(d(i))) d(i) = 0.0;  // an axis not estimated is left as is
    Flight f = WithGyroCorrection(flight, d);
    f.stationary.zupt = false;        // a coast is a coast: no zero-velocity update inside it
    std::vector<int> withheld_block;  // per filter GNSS index
    for (size_t k = 0; k < f.gnss.size(); ++k) {
      const bool held = plan.fold_of_epoch[k] == fold;
      if (held) {
        f.gnss[k].sigma_v_mps = kWithheldSigmaMps;
      } else if (align.gnss_sigma_v_mps > 0.0) {
        f.gnss[k].sigma_v_mps = align.gnss_sigma_v_mps;
      }
      withheld_block.push_back(held ? plan.block_of_epoch[k] : -1);
    }
    const KalmanTrack tr = RunKalmanClosedLoop(f, o, /*smooth=*/false);
    // The filter sees the GNSS epochs after the initial time, in order: match them by time.
    size_t k = 0;
    for (const InnovationSample& in : tr.innovations) {
      while (k < f.gnss.size() && f.gnss[k].t_ns < in.t_ns) ++k;
      if (k >= f.gnss.size() || f.gnss[k].t_ns != in.t_ns) continue;
      const int b = withheld_block[k];
      if (b < 0) continue;
      const double e2 = in.innov_e_mps * in.innov_e_mps, n2 = in.innov_n_mps * in.innov_n_mps;
      sum_e += e2;
      sum_n += n2;
      block_sum[b] += e2 + n2;
      ++block_n[b];
      ++row.epochs;
      row.errors.push_back({in.t_ns, in.innov_e_mps, in.innov_n_mps});
    }
  }
  for (int b = 0; b < plan.blocks; ++b)
    if (block_n[b] > 0) row.block_mse_m2ps2[b] = block_sum[b] / static_cast<double>(block_n[b]);
  if (row.epochs > 0) {
    const double n = static_cast<double>(row.epochs);
    row.rms_e_mps = std::sqrt(sum_e / n);
    row.rms_n_mps = std::sqrt(sum_n / n);
    row.rms_h_mps = std::sqrt((sum_e + sum_n) / n);
  }
  std::sort(
      row.errors.begin(), row.errors.end(),
      [](const VelocityErrorSample& a, const VelocityErrorSample& b) { return a.t_ns < b.t_ns; });
  return row;
}

PairedComparison ComparePaired(const HeldOutRow& row, const HeldOutRow& ref) {
  PairedComparison p;
  p.best = ref.name;
  std::vector<double> d;
  for (size_t b = 0; b < ref.block_mse_m2ps2.size() && b < row.block_mse_m2ps2.size(); ++b) {
    const double m = row.block_mse_m2ps2[b], m0 = ref.block_mse_m2ps2[b];
    if (std::isfinite(m) && std::isfinite(m0) && m > 0.0 && m0 > 0.0) d.push_back(std::log(m / m0));
  }
  p.blocks = static_cast<int>(d.size());
  if (d.empty()) return p;
  double mean = 0.0;
  for (double x : d) mean += x;
  mean /= static_cast<double>(d.size());
  p.mean_log_mse_ratio = mean;
  if (d.size() < 2) return p;
  double ss = 0.0;
  for (double x : d) ss += (x - mean) * (x - mean);
  const double sd = std::sqrt(ss / static_cast<double>(d.size() - 1));
  p.se_log_mse_ratio = sd / std::sqrt(static_cast<double>(d.size()));
  if (p.se_log_mse_ratio > 0.0) {
    p.t = mean / p.se_log_mse_ratio;
  } else {
    p.t = mean > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
  }
  p.significantly_worse = p.blocks >= 4 && p.t > kHeldOutSignificantT;
  return p;
}

void CompareWithBest(std::vector<HeldOutRow>* rows) {
  // The best is the lowest RMS among the rows scored on every fold: a row that scored only the
  // folds where it gave an estimate is measured on other data (on the X-8 .mat log the smoother
  // scored one fold of four and looked best). Only when no row is complete do partial ones count.
  auto complete = [](const HeldOutRow& r) {
    return std::all_of(r.fold_failure.begin(), r.fold_failure.end(),
                       [](const std::string& f) { return f.empty(); });
  };
  const HeldOutRow* best = nullptr;
  for (const bool need_complete : {true, false}) {
    for (const HeldOutRow& r : *rows)
      if (std::isfinite(r.rms_h_mps) && (!need_complete || complete(r)) &&
          (!best || r.rms_h_mps < best->rms_h_mps))
        best = &r;
    if (best) break;
  }
  if (!best) return;
  const HeldOutRow ref = *best;
  for (HeldOutRow& r : *rows) r.paired = ComparePaired(r, ref);
}

std::string HeldOutVerdict(const HeldOutRow& row) {
  if (!std::isfinite(row.rms_h_mps)) return "not scored (no estimate)";
  std::string v = row.paired.best == row.name      ? "best"
                  : row.paired.significantly_worse ? "significantly worse than the best"
                                                   : "not significantly worse than the best";
  const auto failed = std::count_if(row.fold_failure.begin(), row.fold_failure.end(),
                                    [](const std::string& why) { return !why.empty(); });
  if (failed > 0)
    v += Format(" (scored on %ld of %zu folds: the others gave no estimate)",
                static_cast<long>(row.fold_failure.size()) - static_cast<long>(failed),
                row.fold_failure.size());
  return v;
}

}  // namespace driftlab
