// Reference series logged by the vehicle itself (not truth): the onboard EKF's gyro biases.
#pragma once

#include <string>

#include "driftlab/core/flight.h"

namespace driftlab::io {

/// format: umn_thor_nav (nav.csv of the UMN Thor log: p/q/r_bias_radps in FRD; rows before the
/// EKF starts, all zero, are skipped). The biases are rotated to body RFU.
OnboardGyroBias ReadOnboardGyroBias(const std::string& path, const std::string& format);

}  // namespace driftlab::io
