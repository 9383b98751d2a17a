// Time as int64 nanoseconds (basalt's t_ns); dt from integer differences.
#pragma once

#include <cmath>
#include <cstdint>

namespace driftlab {

using TimeNs = std::int64_t;

inline constexpr TimeNs kNsPerSecond = 1000000000LL;

/// Seconds (from a file) to nanoseconds, rounded to the nearest ns.
inline TimeNs SecondsToNs(double t_s) { return static_cast<TimeNs>(std::llround(t_s * 1e9)); }
inline constexpr double NsToSeconds(TimeNs t_ns) { return static_cast<double>(t_ns) * 1e-9; }
/// Duration between two stamps in seconds, computed from the integer difference.
inline constexpr double DtSeconds(TimeNs from_ns, TimeNs to_ns) {
  return static_cast<double>(to_ns - from_ns) * 1e-9;
}

}  // namespace driftlab
