// The files of a simulated flight: imu.csv, gnss.csv, truth.csv and a flight.yaml that loads
// as is and declares the simulated sensor's noise (the flight model).
#pragma once

#include <string>

#include "driftlab/sim/simulator.h"

namespace driftlab::io {

/// Write imu.csv, gnss.csv, truth.csv and flight.yaml into dir (which must exist).
void WriteSimulation(const sim::SimOutput& sim, const std::string& dir);

}  // namespace driftlab::io
