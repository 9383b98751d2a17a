#include "driftlab/ins/stationary_detector.h"

#include <algorithm>
#include <cmath>

#include "driftlab/core/units.h"

namespace driftlab {

std::vector<StationarySegment> DetectStationarySegments(const Flight& flight) {
  const StationaryOptions& o = flight.stationary;
  std::vector<StationarySegment> segments;
  if (!o.detect || flight.imu.size() < 2) return segments;
  const TimeNs window_ns = SecondsToNs(o.window_s);
  const double gyro_max_radps = units::DegToRad(o.gyro_std_max_deg_per_s);

  // Windows [start, start + window) of IMU samples, each judged on its own.
  struct Window {
    TimeNs from_ns, to_ns;
    bool still;
  };
  std::vector<Window> windows;
  size_t g = 0;  // first GNSS epoch not before the window's start minus one window
  TimeNs prev_ns = flight.initial.t_ns;
  size_t k = 0;
  while (k < flight.imu.size()) {
    const TimeNs from_ns = prev_ns;
    Vec3 sum_w = Vec3::Zero(), sum_ww = Vec3::Zero(), sum_f = Vec3::Zero(), sum_ff = Vec3::Zero();
    int n = 0;
    while (k < flight.imu.size() && flight.imu[k].t_ns - from_ns <= window_ns) {
      const ImuSample& s = flight.imu[k];
      const double dt = DtSeconds(prev_ns, s.t_ns);
      if (dt > 0.0) {
        const Vec3 w = s.dtheta_b / dt, f = s.dvel_b / dt;
        sum_w += w;
        sum_ww += w.cwiseProduct(w);
        sum_f += f;
        sum_ff += f.cwiseProduct(f);
        ++n;
      }
      prev_ns = s.t_ns;
      ++k;
    }
    if (n == 0) {  // a step longer than a window: not judged
      if (k < flight.imu.size()) prev_ns = flight.imu[k].t_ns;
      ++k;
      continue;
    }
    const Vec3 mw = sum_w / n, mf = sum_f / n;
    const Vec3 var_w = (sum_ww / n - mw.cwiseProduct(mw)).cwiseMax(0.0);
    const Vec3 var_f = (sum_ff / n - mf.cwiseProduct(mf)).cwiseMax(0.0);
    bool still = n >= 3 && var_w.cwiseSqrt().maxCoeff() < gyro_max_radps &&
                 var_f.cwiseSqrt().maxCoeff() < o.accel_std_max_mps2;
    // GNSS in [from - window, to + window]: at least one epoch, and every speed below the limit.
    while (g < flight.gnss.size() && flight.gnss[g].t_ns < from_ns - window_ns) ++g;
    int epochs = 0;
    for (size_t j = g; j < flight.gnss.size() && flight.gnss[j].t_ns <= prev_ns + window_ns; ++j) {
      ++epochs;
      if (flight.gnss[j].v_n.head<2>().norm() >= o.gnss_speed_max_mps) still = false;
    }
    if (epochs == 0) still = false;
    windows.push_back({from_ns, prev_ns, still});
  }

  // Runs of stationary windows, long enough, less the margins.
  const TimeNs margin_ns = SecondsToNs(o.margin_s);
  for (size_t i = 0; i < windows.size();) {
    if (!windows[i].still) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j + 1 < windows.size() && windows[j + 1].still &&
           windows[j + 1].from_ns == windows[j].to_ns)
      ++j;
    StationarySegment seg{windows[i].from_ns, windows[j].to_ns};
    // The flight's own start is no edge of motion: no margin there.
    if (seg.from_ns != flight.initial.t_ns) seg.from_ns += margin_ns;
    seg.to_ns -= margin_ns;
    if (seg.to_ns > seg.from_ns && seg.DurationS() >= o.min_duration_s - 2.0 * o.margin_s)
      segments.push_back(seg);
    i = j + 1;
  }
  return segments;
}

bool InSegment(const std::vector<StationarySegment>& segments, TimeNs t_ns) {
  auto it = std::lower_bound(segments.begin(), segments.end(), t_ns,
                             [](const StationarySegment& s, TimeNs t) { return s.to_ns < t; });
  return it != segments.end() && it->from_ns <= t_ns && t_ns <= it->to_ns;
}

}  // namespace driftlab
