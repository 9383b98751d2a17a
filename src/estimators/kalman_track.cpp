#include "driftlab/estimators/kalman_track.h"

#include <cmath>

namespace driftlab {

Vec3 SettlingTimeS(const std::vector<DriftHistorySample>& history, const Vec3& final_b,
                   const Vec3& band_b) {
  Vec3 t_s = Vec3::Constant(kNaN);
  if (history.empty()) return t_s;
  const TimeNs t0 = history.front().t_ns;
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(final_b(a))) continue;
    // Walk back from the end to the last sample outside the band.
    TimeNs settled = t0;
    bool any = false;
    for (size_t k = history.size(); k-- > 0;) {
      const double d = history[k].drift_b(a);
      if (!std::isfinite(d)) continue;
      any = true;
      if (std::abs(d - final_b(a)) > band_b(a)) {
        settled = k + 1 < history.size() ? history[k + 1].t_ns : history[k].t_ns;
        break;
      }
    }
    if (any) t_s(a) = DtSeconds(t0, settled);
  }
  return t_s;
}

}  // namespace driftlab
