#pragma once
// A part of a flight in time: the flight from another initial state up to a later time, with
// the IMU, GNSS, truth and onboard samples of that span and everything else as it was (the
// model, the options, the latency). The drift-constancy check solves a flight's two halves
// apart with it.
#include "driftlab/core/flight.h"

namespace driftlab {

/// The flight from `initial` (its time and state) to `to_ns`: the IMU samples strictly after
/// initial.t_ns and at or before to_ns, the GNSS epochs (by time of validity) and truth states
/// in the same span. The name gets the span in seconds from the flight's start.
Flight FlightSpan(const Flight& flight, const NavState& initial, TimeNs to_ns);

}  // namespace driftlab
