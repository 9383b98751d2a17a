#include "driftlab/estimators/kalman_options.h"

namespace driftlab {

bool KalmanOptions::Validate(std::string* /*why*/) const { return true; }

void LoadKalmanOptions(io::YamlMap& m, KalmanOptions* /*o*/) { m.CheckUnknown(); }

}  // namespace driftlab
