// A simulation scenario (sim/scenario.h) read strictly from YAML: every bad or unknown key is
// reported at once with its line, every number is range-checked (docs/input_ranges.md), and the
// periods and sample count the simulator needs are checked here, so `simulate` cannot fail late.
#pragma once

#include <string>

#include "driftlab/sim/scenario.h"

namespace driftlab::io {

/// Load a scenario YAML; throws InputError listing every bad key.
sim::Scenario LoadScenario(const std::string& path);

}  // namespace driftlab::io
