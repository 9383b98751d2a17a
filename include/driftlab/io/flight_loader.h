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

struct LoadOptions {
  /// Read truth.file into Flight::truth (up to end_t_s or the IMU's end). No command needs the
  /// reference trajectory (truth.drift_deg_per_h is read either way), so by default the file is
  /// only checked to exist and is not parsed: tests and tools that compare with it ask for it.
  bool truth_trajectory = false;
};

/// Load and validate a flight file; throws InputError listing every problem found.
FlightSetup LoadFlightSetup(const std::string& yaml_path, const LoadOptions& options = {});
/// The flight alone (data and flight model).
Flight LoadFlight(const std::string& yaml_path, const LoadOptions& options = {});

}  // namespace driftlab::io
