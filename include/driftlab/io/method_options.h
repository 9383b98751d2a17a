// The YAML sections of the methods (`kalman:`, `compensation:`, `smoother:`), read strictly:
// unknown keys are errors, every number is range-checked (docs/input_ranges.md). The option
// structs live with their estimators and know nothing of YAML; this is the only place that
// reads them from a file.
#pragma once

#include "driftlab/core/flight_model.h"
#include "driftlab/estimators/compensation_options.h"
#include "driftlab/estimators/kalman_options.h"
#include "driftlab/estimators/smoother_options.h"
#include "driftlab/io/strict_yaml.h"

namespace driftlab::io {

/// Read `kalman:` into *o (keys that are absent keep the value *o has).
void LoadKalmanOptions(YamlMap& m, KalmanOptions* o);
/// Read `compensation:` into *o.
void LoadCompensationOptions(YamlMap& m, CompensationOptions* o);
/// Read `smoother:` into *o.
void LoadSmootherOptions(YamlMap& m, SmootherOptions* o);

/// Every option of a section as YAML (the keys Load*Options reads, every default included): the
/// method sections of the effective configuration (config.yaml). Load*Options of the result
/// gives the same options back.
YAML::Node KalmanOptionsYaml(const KalmanOptions& o);
YAML::Node CompensationOptionsYaml(const CompensationOptions& o);
YAML::Node SmootherOptionsYaml(const SmootherOptions& o);

/// The options a method starts from on a flight: its defaults with the flight model's noise and
/// priors; its YAML section (Load*Options) then overrides. Every method sees the same model.
KalmanOptions KalmanOptionsFor(const FlightModel& model);
SmootherOptions SmootherOptionsFor(const FlightModel& model);

/// Append to `model->entries` the effective value and source of each option of `section` that
/// comes from the flight model: the section's own name where it set the key, else the model's
/// source for that quantity.
void RecordMethodSources(const YamlMap& section, const KalmanOptions& o, FlightModel* model);
void RecordMethodSources(const YamlMap& section, const SmootherOptions& o, FlightModel* model);

}  // namespace driftlab::io
