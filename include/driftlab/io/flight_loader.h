// The flight file: a strict YAML (unknown keys are errors naming the key) that names the logs,
// their formats and axes, the GNSS latency, the initial state and the options of each job.
// Paths are relative to the YAML file.
#pragma once

#include <string>

#include "driftlab/io/flight.h"

namespace driftlab::io {

/// Load and validate a flight; throws InputError listing every problem found.
Flight LoadFlight(const std::string& yaml_path);

}  // namespace driftlab::io
