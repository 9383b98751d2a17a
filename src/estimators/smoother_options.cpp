#include "driftlab/estimators/smoother_options.h"

namespace driftlab {

bool SmootherOptions::Validate(std::string* /*why*/) const { return true; }

void LoadSmootherOptions(io::YamlMap& m, SmootherOptions* /*o*/) { m.CheckUnknown(); }

}  // namespace driftlab
