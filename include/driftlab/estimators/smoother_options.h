// Options of the batch least-squares smoother (method 3, solvers/), YAML `smoother:`.
// Declared in the core so the flight loader can validate them without linking Ceres.
#pragma once

#include <string>

#include "driftlab/io/strict_yaml.h"

namespace driftlab {

struct SmootherOptions {
  bool Validate(std::string* why) const;
};

void LoadSmootherOptions(io::YamlMap& m, SmootherOptions* o);

}  // namespace driftlab
