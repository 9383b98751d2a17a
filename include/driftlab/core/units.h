// Units and conversions. SI inside the library; human units only at the edges, converted once
// through these named constants.
#pragma once

namespace driftlab::units {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;
inline constexpr double kArcsecToRad = kDegToRad / 3600.0;
inline constexpr double kSecondsPerHour = 3600.0;

/// deg/h -> rad/s (gyro drift).
inline constexpr double kDegPerHourToRadPerSec = kDegToRad / kSecondsPerHour;
/// rad/s -> deg/h.
inline constexpr double kRadPerSecToDegPerHour = 1.0 / kDegPerHourToRadPerSec;
/// deg/sqrt(h) -> rad/sqrt(s) (angle random walk).
inline constexpr double kDegPerSqrtHourToRadPerSqrtSec = kDegToRad / 60.0;
/// (m/s)/sqrt(h) -> (m/s)/sqrt(s) (velocity random walk).
inline constexpr double kMpsPerSqrtHourToMpsPerSqrtSec = 1.0 / 60.0;

/// The largest gyro drift (and drift sigma) any input may state: 1e5 deg/h = 28 deg/s, far beyond
/// the worst MEMS turn-on bias; a larger value is a unit or column mistake.
inline constexpr double kMaxDriftDegPerH = 1.0e5;

inline constexpr double DegToRad(double deg) { return deg * kDegToRad; }
inline constexpr double RadToDeg(double rad) { return rad * kRadToDeg; }
inline constexpr double DegPerHourToRadPerSec(double x) { return x * kDegPerHourToRadPerSec; }
inline constexpr double RadPerSecToDegPerHour(double x) { return x * kRadPerSecToDegPerHour; }

}  // namespace driftlab::units
