// Options of the Kalman filter drift estimator (method 1), YAML section `kalman:`.
#pragma once

#include <string>

#include "driftlab/io/strict_yaml.h"

namespace driftlab {

struct KalmanOptions {
  bool Validate(std::string* why) const;
};

/// Read the `kalman:` section strictly (unknown keys are errors).
void LoadKalmanOptions(io::YamlMap& m, KalmanOptions* o);

}  // namespace driftlab
