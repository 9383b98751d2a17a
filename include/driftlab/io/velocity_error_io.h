// velocity_error.csv: t_s,dv_e_mps,dv_n_mps (INS minus GNSS at the GNSS times of validity).
#pragma once

#include <string>
#include <vector>

#include "driftlab/ins/free_inertial.h"

namespace driftlab::io {

inline const char* kVelocityErrorHeader = "t_s,dv_e_mps,dv_n_mps";

void WriteVelocityError(const std::string& path, const std::vector<VelocityErrorSample>& dv);

}  // namespace driftlab::io
