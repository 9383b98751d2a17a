#include "driftlab/core/earth.h"

#include <cmath>

namespace driftlab::earth {

Radii RadiiAt(double lat_rad) {
  const double s = std::sin(lat_rad);
  const double w2 = 1.0 - kE2 * s * s;
  const double w = std::sqrt(w2);
  return {kA * (1.0 - kE2) / (w2 * w), kA / w};
}

double NormalGravity(double lat_rad, double h_m) {
  // Somigliana's closed formula on the ellipsoid.
  const double s2 = std::sin(lat_rad) * std::sin(lat_rad);
  const double k = (kB * kGammaPole) / (kA * kGammaEquator) - 1.0;
  const double g0 = kGammaEquator * (1.0 + k * s2) / std::sqrt(1.0 - kE2 * s2);
  // Second-order free-air correction (NIMA TR8350.2 eq. 4-3).
  const double m = kOmegaIe * kOmegaIe * kA * kA * kB / kGM;
  return g0 * (1.0 - 2.0 / kA * (1.0 + kF + m - 2.0 * kF * s2) * h_m + 3.0 / (kA * kA) * h_m * h_m);
}

Vec3 EarthRateN(double lat_rad) {
  return {0.0, kOmegaIe * std::cos(lat_rad), kOmegaIe * std::sin(lat_rad)};
}

Vec3 TransportRateN(const Vec3& v_n, double lat_rad, double h_m) {
  const Radii r = RadiiAt(lat_rad);
  const double rn = r.R_N + h_m;
  return {-v_n.y() / (r.R_M + h_m), v_n.x() / rn, v_n.x() * std::tan(lat_rad) / rn};
}

Eigen::Vector2d EnOffsetM(double lat0_rad, double lon0_rad, double lat_rad, double lon_rad) {
  const Radii r = RadiiAt(lat0_rad);
  return {(lon_rad - lon0_rad) * r.R_N * std::cos(lat0_rad), (lat_rad - lat0_rad) * r.R_M};
}

}  // namespace driftlab::earth
