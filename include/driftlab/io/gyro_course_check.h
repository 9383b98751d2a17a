// Are the gyros in the declared unit? A rate in deg/s under a rad/s header is caught by its
// magnitude only when the vehicle turns fast (above 40 "rad/s"). A gentle flight is caught here:
// the gyros' rotation about the local vertical is compared with the GNSS course change over the
// same 5-s windows. With the right unit the two agree (gain about 1); a deg/s log read as rad/s
// gives a gain of about 57.3.
#pragma once

#include <limits>
#include <vector>

#include "driftlab/core/flight.h"

namespace driftlab::io {

struct GyroCourseFit {
  /// Least-squares gain of the gyros' heading change on the GNSS course change (1 expected).
  double gain = 0.0;
  double gain_sigma = std::numeric_limits<double>::infinity();  ///< standard error of the gain
  /// The fit's constant rate about the vertical (gyro bias plus Earth rate), rad/s.
  double offset_radps = 0.0;
  int turning_windows = 0;         ///< windows whose course change is a turn (the fit's data)
  double course_change_rad = 0.0;  ///< sum of |course change| over those windows
  bool conclusive = false;         ///< enough turning to judge the unit
  /// Median over the windows with a steady course of the gyros' whole rate |dtheta| / dt
  /// (bias, Earth rate and the small attitude motion of straight flight), rad/s; NaN if none.
  double steady_rate_radps = std::numeric_limits<double>::quiet_NaN();
  int steady_windows = 0;
};

struct GyroCourseCheckOptions {
  double min_ground_speed_mps = 5.0;  ///< below it the GNSS course is noise (hover, taxi)
  double max_interval_s = 2.0;        ///< a longer GNSS step (outage) ends a window
  double window_s = 5.0;              ///< GNSS intervals are summed into windows this long
  /// A window is a turn when its course change is above this many sigmas of the course noise
  /// (sigma_v / speed at both ends) and above min_window_course_change_deg.
  double min_turn_sigma = 5.0;
  double min_window_course_change_deg = 2.0;
  double max_load_factor = 3.0;         ///< bank correction limited to cos(bank) >= 1/3
  double min_course_change_deg = 20.0;  ///< total over the turning windows
  int min_turning_windows = 3;          ///< turning windows
  int min_straight_windows = 5;         ///< fewer: the offset is not fitted (zero)
  double max_gain_sigma = 2.0;          ///< a less certain fit is not conclusive
};

/// Fit of the gyros' rotation about the vertical (the specific-force direction, corrected for
/// the bank by the load factor) on the GNSS course change, over the turning windows.
GyroCourseFit FitGyroToGnssCourse(const std::vector<ImuSample>& imu,
                                  const std::vector<GnssSample>& gnss,
                                  const GyroCourseCheckOptions& options = {});

/// Gain above which the gyros are reported as likely deg/s (geometric middle of 1 and 57.3).
inline constexpr double kGyroCourseDegPerSecGain = 7.5;

/// A steady-course rate above max(this floor, kGyroSteadyRatePriorSigmas x the grade's drift
/// prior) is no bias a sensor of that grade has: the gyros are in another unit or scaled.
/// The floor covers the attitude motion of straight flight in turbulence (a few deg/s).
inline constexpr double kGyroSteadyRateFloorDegPerS = 10.0;
inline constexpr double kGyroSteadyRatePriorSigmas = 10.0;
inline constexpr int kGyroSteadyMinWindows = 2;

}  // namespace driftlab::io
