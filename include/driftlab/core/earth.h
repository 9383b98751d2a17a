// WGS-84 earth model in the navigation frame (ENU): radii, normal gravity with height, earth
// rate and transport rate.
#pragma once

#include "driftlab/core/rotation.h"

namespace driftlab::earth {

inline constexpr double kA = 6378137.0;                ///< semi-major axis, m
inline constexpr double kF = 1.0 / 298.257223563;      ///< flattening
inline constexpr double kE2 = kF * (2.0 - kF);         ///< first eccentricity squared
inline constexpr double kB = kA * (1.0 - kF);          ///< semi-minor axis, m
inline constexpr double kOmegaIe = 7.292115e-5;        ///< earth rate, rad/s
inline constexpr double kGM = 3.986004418e14;          ///< m^3/s^2
inline constexpr double kGammaEquator = 9.7803253359;  ///< normal gravity at the equator, m/s^2
inline constexpr double kGammaPole = 9.8321849378;     ///< normal gravity at the pole, m/s^2

struct Radii {
  double R_M;  ///< meridian radius of curvature, m
  double R_N;  ///< prime-vertical radius of curvature, m
};

Radii RadiiAt(double lat_rad);

/// Normal gravity magnitude (Somigliana on the ellipsoid with the second-order height
/// correction), m/s^2. Gravity vector in ENU is [0, 0, -NormalGravity].
double NormalGravity(double lat_rad, double h_m);

/// Earth rate in the navigation frame: [0, Omega cos(lat), Omega sin(lat)].
Vec3 EarthRateN(double lat_rad);

/// Transport rate of the ENU frame over the earth:
/// [-V_N/(R_M+h), V_E/(R_N+h), V_E tan(lat)/(R_N+h)].
Vec3 TransportRateN(const Vec3& v_n, double lat_rad, double h_m);

/// Local-level metric offset in metres (east, north) of (lat, lon) from (lat0, lon0), using the
/// radii at lat0. Good to millimetres over the distances where position errors are compared.
Eigen::Vector2d EnOffsetM(double lat0_rad, double lon0_rad, double lat_rad, double lon_rad);

}  // namespace driftlab::earth
