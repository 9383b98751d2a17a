// The flight file: a strict YAML (unknown keys are errors naming the key) that names the logs,
// their formats and axes, the GNSS latency, the initial state and the options of each job.
// Paths are relative to the YAML file.
#pragma once

#include <string>

#include "driftlab/core/flight.h"
#include "driftlab/estimators/compensation_options.h"
#include "driftlab/estimators/kalman_options.h"
#include "driftlab/estimators/smoother_options.h"
#include "driftlab/harness/compare_options.h"

namespace driftlab::io {

/// A flight file as loaded: the flight (data and flight model) and the options of each method
/// and of the comparison, each method's already resolved against the flight model (method
/// section > imu:/initial: keys > grade preset > built-in default).
struct FlightSetup {
  Flight flight;
  KalmanOptions kalman;
  CompensationOptions compensation;
  SmootherOptions smoother;
  CompareOptions compare;
};

/// Load and validate a flight file; throws InputError listing every problem found.
FlightSetup LoadFlightSetup(const std::string& yaml_path);
/// The flight alone (data and flight model).
Flight LoadFlight(const std::string& yaml_path);

}  // namespace driftlab::io
