// drift.csv: t_s,drift_x_deg_per_h,drift_y_deg_per_h,drift_z_deg_per_h,
//            sigma_x_deg_per_h,sigma_y_deg_per_h,sigma_z_deg_per_h
// A value a method does not have at that time (NaN inside) is an empty field.
#pragma once

#include <string>
#include <vector>

#include "driftlab/estimators/estimator.h"

namespace driftlab::io {

inline const char* kDriftHeader =
    "t_s,drift_x_deg_per_h,drift_y_deg_per_h,drift_z_deg_per_h,sigma_x_deg_per_h,"
    "sigma_y_deg_per_h,sigma_z_deg_per_h";

void WriteDriftHistory(const std::string& path, const std::vector<DriftHistorySample>& history);

}  // namespace driftlab::io
