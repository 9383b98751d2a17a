#include "driftlab/core/flight.h"

namespace driftlab {

bool InsOptions::Validate(std::string* why) const {
  if (!(vertical_time_constant_s > 0.0 && vertical_time_constant_s <= 1.0e5))
    return *why = "ins.vertical_time_constant_s must be in (0, 1e5] s", false;
  if (!(nav_rate_hz >= 1.0e-3 && nav_rate_hz <= 1000.0))
    return *why = "ins.nav_rate_hz must be in [0.001, 1000] Hz", false;
  return true;
}

}  // namespace driftlab
