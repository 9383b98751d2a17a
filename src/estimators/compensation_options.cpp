#include "driftlab/estimators/compensation_options.h"

namespace driftlab {

bool CompensationOptions::Validate(std::string* /*why*/) const { return true; }

void LoadCompensationOptions(io::YamlMap& m, CompensationOptions* /*o*/) { m.CheckUnknown(); }

}  // namespace driftlab
