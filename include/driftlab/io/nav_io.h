// truth.csv (input) and nav.csv (output): t_s,lat_deg,lon_deg,h_m,v_e_mps,v_n_mps,v_u_mps,
// roll_deg,pitch_deg,heading_deg.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "driftlab/core/nav_state.h"

namespace driftlab::io {

inline const char* kNavHeader =
    "t_s,lat_deg,lon_deg,h_m,v_e_mps,v_n_mps,v_u_mps,roll_deg,pitch_deg,heading_deg";

/// Reads up to the first row at or after `until_ns` (the whole file by default) and stops there.
std::vector<NavState> ReadNav(const std::string& path,
                              TimeNs until_ns = std::numeric_limits<TimeNs>::max());
void WriteNav(const std::string& path, const std::vector<NavState>& nav);

}  // namespace driftlab::io
