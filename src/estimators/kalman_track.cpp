#include "driftlab/estimators/kalman_track.h"

#include <cmath>
#include <stdexcept>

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

}  // namespace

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
