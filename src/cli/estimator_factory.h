// Dispatch on the method name: the only place that knows every estimator (the smoother lives
// in solvers/, the others in the core library).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "driftlab/estimators/estimator.h"
#include "driftlab/io/flight_loader.h"

namespace driftlab::cli {

/// Method names accepted on the command line, in report order (harness MethodNames()).
const std::vector<std::string>& KnownMethods();

/// One estimator by name (kalman, kalman_rts, compensation, smoother, static) with its options from
/// the flight file; throws InputError for an unknown name.
std::unique_ptr<DriftEstimator> MakeEstimator(const std::string& method,
                                              const io::FlightSetup& setup);

/// Throws InputError (naming `where`) when a list of methods is empty, names an unknown method
/// or names one twice (it would run twice and write its columns twice).
void CheckMethodList(const std::vector<std::string>& methods, const std::string& where);

}  // namespace driftlab::cli
