// GNSS log readers: canonical gnss.csv and the bundled datasets' GPS formats.
#pragma once

#include <string>
#include <vector>

#include "driftlab/core/flight.h"
#include "driftlab/io/mat_columns.h"

namespace driftlab::io {

/// Accepted ranges of the per-row sigma columns (and of gnss.sigma_v_mps / sigma_pos_m).
inline constexpr double kMaxSigmaVMps = 100.0;
inline constexpr double kMaxSigmaPosM = 1.0e5;

struct GnssReadOptions {
  std::string format = "canonical";  ///< canonical | inertialnav_x8 | umn_thor | mat
  MatColumns mat;                    ///< format mat only: where the layout's columns are
  double latency_s = 0.0;            ///< time of validity = t_s - latency_s
  double sigma_v_mps = 0.05;         ///< used where the file has no sigma column
  double sigma_pos_m = 2.0;
};

inline const char* kGnssHeader =
    "t_s,lat_deg,lon_deg,h_m,v_e_mps,v_n_mps,v_u_mps,sigma_v_mps,sigma_pos_m";

std::vector<GnssSample> ReadGnss(const std::string& path, const GnssReadOptions& options);
void WriteGnss(const std::string& path, const std::vector<GnssSample>& gnss);

}  // namespace driftlab::io
