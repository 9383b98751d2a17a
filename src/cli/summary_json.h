// summary.json fragments: one estimate as JSON in human units (deg/h), null for an axis a method
// does not estimate.
#pragma once

#include <nlohmann/json.hpp>

#include "driftlab/estimators/estimator.h"
#include "driftlab/ins/free_inertial.h"

namespace driftlab::cli {

using Json = nlohmann::ordered_json;

/// A number, or null when it is not finite.
Json Number(double x);
/// [x, y, z] in deg/h from rad/s; NaN -> null.
Json DegPerHour(const Vec3& radps);
/// {"drift_deg_per_h", "sigma_deg_per_h", ["error_deg_per_h"], "wall_s", "diagnostics", ...}.
Json EstimateJson(const DriftEstimate& e, const Flight& flight);
Json StatsJson(const VelocityErrorStats& s);
/// The flight model: {"grade", "values": {key: {"value", "source"}}, "notes": [...]}: every
/// effective value a method used, where it came from (grade, imu, initial, gnss, a method's
/// section, default).
Json ModelJson(const FlightModel& m);
/// The flight's GNSS latency (declared, or estimated with its sigma) and epoch count.
Json GnssJson(const Flight& flight);
/// The stationary segments the methods see.
Json StationaryJson(const Flight& flight);
/// Write JSON to a file (pretty-printed).
void WriteJson(const std::string& path, const Json& j);

}  // namespace driftlab::cli
