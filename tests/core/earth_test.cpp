#include "driftlab/core/earth.h"

#include <gtest/gtest.h>

#include "driftlab/core/units.h"

#ifdef DRIFTLAB_HAVE_GEOGRAPHICLIB
#include <GeographicLib/NormalGravity.hpp>
#endif

namespace driftlab {
namespace {

TEST(Earth, RadiiAtEquatorAndPole) {
  const earth::Radii eq = earth::RadiiAt(0.0);
  EXPECT_NEAR(eq.R_N, earth::kA, 1e-6);
  EXPECT_NEAR(eq.R_M, earth::kA * (1 - earth::kE2), 1e-6);
  const earth::Radii pole = earth::RadiiAt(units::kPi / 2);
  EXPECT_NEAR(pole.R_M, pole.R_N, 1e-6);
}

TEST(Earth, NormalGravityKnownValues) {
  EXPECT_NEAR(earth::NormalGravity(0.0, 0.0), 9.7803253359, 1e-9);
  EXPECT_NEAR(earth::NormalGravity(units::kPi / 2, 0.0), 9.8321849378, 1e-9);
  // Free-air gradient about -3.086e-6 s^-2.
  const double lat = units::DegToRad(55.75);
  EXPECT_NEAR((earth::NormalGravity(lat, 1000.0) - earth::NormalGravity(lat, 0.0)) / 1000.0,
              -3.086e-6, 0.01e-6);
}

#ifdef DRIFTLAB_HAVE_GEOGRAPHICLIB
TEST(Earth, SomiglianaAgreesWithGeographicLibNormalGravity) {
  const GeographicLib::NormalGravity& grav = GeographicLib::NormalGravity::WGS84();
  for (double lat_deg : {-80.0, -37.96, 0.0, 12.5, 45.33, 55.75, 80.0}) {
    for (double h : {0.0, 600.0, 3000.0, 12000.0}) {
      double gy, gz;
      const double g = grav.Gravity(lat_deg, h, gy, gz);
      (void)g;
      // GeographicLib: gz is the downward component (negative); the along-meridian part is tiny.
      EXPECT_NEAR(earth::NormalGravity(units::DegToRad(lat_deg), h), -gz, 2e-6)
          << lat_deg << " " << h;
    }
  }
}
#endif

TEST(Earth, TransportRateSigns) {
  const double lat = units::DegToRad(55.75);
  const Vec3 w = earth::TransportRateN(Vec3(10.0, 20.0, 0.0), lat, 600.0);
  EXPECT_LT(w.x(), 0.0);  // northward motion rotates the frame about -East
  EXPECT_GT(w.y(), 0.0);
  EXPECT_GT(w.z(), 0.0);
  EXPECT_NEAR(earth::EarthRateN(lat).norm(), earth::kOmegaIe, 1e-18);
}

}  // namespace
}  // namespace driftlab
