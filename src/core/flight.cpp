#include "driftlab/core/flight.h"

namespace driftlab {

bool InsOptions::Validate(std::string* why) const {
  if (!(vertical_time_constant_s > 0.0 && vertical_time_constant_s <= 1.0e5))
    return *why = "ins.vertical_time_constant_s must be in (0, 1e5] s", false;
  if (!(nav_rate_hz >= 1.0e-3 && nav_rate_hz <= 1000.0))
    return *why = "ins.nav_rate_hz must be in [0.001, 1000] Hz", false;
  return true;
}

bool StationaryOptions::Validate(std::string* why) const {
  if (!(window_s >= 0.05 && window_s <= 60.0))
    return *why = "stationary.window_s must be in [0.05, 60] s", false;
  if (!(min_duration_s >= window_s && min_duration_s <= 1.0e5))
    return *why = "stationary.min_duration_s must be in [window_s, 1e5] s", false;
  if (!(margin_s >= 0.0 && 2.0 * margin_s < min_duration_s))
    return *why = "stationary.margin_s must be >= 0 and less than half of min_duration_s", false;
  if (!(zupt_sigma_mps > 0.0 && zupt_sigma_mps <= 10.0))
    return *why = "stationary.zupt_sigma_mps must be in (0, 10] m/s", false;
  if (!(zupt_interval_s >= 0.01 && zupt_interval_s <= 60.0))
    return *why = "stationary.zupt_interval_s must be in [0.01, 60] s", false;
  return true;
}

}  // namespace driftlab
