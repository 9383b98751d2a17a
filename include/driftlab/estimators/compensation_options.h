// Options of the compensation (Schuler-loop feedback) estimator (method 2), YAML `compensation:`.
#pragma once

#include <string>

#include "driftlab/io/strict_yaml.h"

namespace driftlab {

struct CompensationOptions {
  bool Validate(std::string* why) const;
};

void LoadCompensationOptions(io::YamlMap& m, CompensationOptions* o);

}  // namespace driftlab
