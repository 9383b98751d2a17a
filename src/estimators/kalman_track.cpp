#include "driftlab/estimators/kalman_track.h"

#include <cmath>
#include <stdexcept>

#include "driftlab/core/format.h"
#include "driftlab/core/units.h"

namespace driftlab {
namespace {

/// t(k): the time of sample k; drift(k): its drift (rad/s).
template <class TimeOf, class DriftOf>
Vec3 Settling(size_t size, const TimeOf& t, const DriftOf& drift, const Vec3& final_b,
              const Vec3& band_b) {
  Vec3 t_s = Vec3::Constant(kNaN);
  if (size == 0) return t_s;
  const TimeNs t0 = t(0);
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(final_b(a))) continue;
    // Walk back from the end to the last sample outside the band.
    TimeNs settled = t0;
    bool any = false;
    for (size_t k = size; k-- > 0;) {
      const double d = drift(k)(a);
      if (!std::isfinite(d)) continue;
      any = true;
      if (std::abs(d - final_b(a)) > band_b(a)) {
        settled = k + 1 < size ? t(k + 1) : t(k);
        break;
      }
    }
    if (any) t_s(a) = DtSeconds(t0, settled);
  }
  return t_s;
}

/// A final drift beyond this many prior sigmas is a diverged filter, not an estimate.
constexpr double kDivergedPriorSigmas = 5.0;

}  // namespace

std::string KalmanDivergence(const KalmanTrack& tr, const KalmanOptions& o, bool smooth) {
  const std::vector<Vec3>& d = smooth ? tr.drift_smooth_b : tr.drift_b;
  if (d.empty()) return "";
  const double prior_radps = units::DegPerHourToRadPerSec(o.drift_sigma_deg_per_h);
  const double end = d.back().cwiseAbs().maxCoeff();
  if (end > kDivergedPriorSigmas * prior_radps)
    return Format("a drift of %.0f deg/h, more than %.0f times the prior sigma of %.0f deg/h",
                  end * units::kRadPerSecToDegPerHour, kDivergedPriorSigmas,
                  o.drift_sigma_deg_per_h);
  if (tr.gnss_epochs >= 10 && tr.rejected > tr.gnss_epochs / 2)
    return Format("%ld of %ld GNSS epochs rejected by the gate", tr.rejected, tr.gnss_epochs);
  return "";
}

Vec3 SettlingTimeS(const std::vector<DriftHistorySample>& history, const Vec3& final_b,
                   const Vec3& band_b) {
  return Settling(
      history.size(), [&](size_t k) { return history[k].t_ns; },
      [&](size_t k) -> const Vec3& { return history[k].drift_b; }, final_b, band_b);
}

Vec3 SettlingTimeS(const std::vector<TimeNs>& t_ns, const std::vector<Vec3>& drift_b,
                   const Vec3& final_b, const Vec3& band_b) {
  if (t_ns.size() != drift_b.size())
    throw std::logic_error("SettlingTimeS: as many times as drifts are needed");
  return Settling(
      t_ns.size(), [&](size_t k) { return t_ns[k]; },
      [&](size_t k) -> const Vec3& { return drift_b[k]; }, final_b, band_b);
}

}  // namespace driftlab
