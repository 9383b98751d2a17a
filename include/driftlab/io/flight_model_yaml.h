// The flight-model keys of a flight file (issue 12): `imu.grade`, `imu.arw_deg_per_sqrt_h`,
// `imu.vrw_mps_per_sqrt_h`, `imu.drift_sigma_deg_per_h`, `imu.accel_bias_sigma_mps2`,
// `imu.mounting_deg`, `initial.attitude_sigma_deg`, `initial.heading_sigma_deg`,
// `initial.velocity_sigma_mps`, `initial.position_sigma_m`, `gnss.lever_arm_b_m`.
#pragma once

#include "driftlab/core/flight_model.h"
#include "driftlab/io/strict_yaml.h"

namespace driftlab::io {

/// Read the model's keys from the `imu:`, `initial:` and `gnss:` sections; every value gets an
/// entry with its source (imu | initial | gnss | grade | default), and what was assumed because
/// the flight did not say it gets a note.
FlightModel LoadFlightModel(YamlMap& imu, YamlMap& initial, YamlMap& gnss);

}  // namespace driftlab::io
