// Stationary segments of a flight: the vehicle at rest on the ground before take-off or after
// landing, told apart by the GNSS speed and the IMU's variance (StationaryOptions).
#pragma once

#include <vector>

#include "driftlab/core/flight.h"

namespace driftlab {

/// The segments inside the flight's IMU span, in time order (none when stationary.detect is
/// false). A window without a GNSS epoch within window_s of it is never stationary: the GNSS
/// speed must confirm the rest.
std::vector<StationarySegment> DetectStationarySegments(const Flight& flight);

/// Whether t_ns lies inside one of `segments` (sorted).
bool InSegment(const std::vector<StationarySegment>& segments, TimeNs t_ns);

}  // namespace driftlab
