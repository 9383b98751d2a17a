// truth.csv (input) and nav.csv (output): t_s,lat_deg,lon_deg,h_m,v_e_mps,v_n_mps,v_u_mps,
// roll_deg,pitch_deg,heading_deg.
#pragma once

#include <string>
#include <vector>

#include "driftlab/core/nav_state.h"

namespace driftlab::io {

inline const char* kNavHeader =
    "t_s,lat_deg,lon_deg,h_m,v_e_mps,v_n_mps,v_u_mps,roll_deg,pitch_deg,heading_deg";

std::vector<NavState> ReadNav(const std::string& path);
void WriteNav(const std::string& path, const std::vector<NavState>& nav);

}  // namespace driftlab::io
