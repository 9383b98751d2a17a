// What `compare` runs and how it scores (YAML section `compare:`), and the one list of the
// methods driftlab has: the loader checks names against it, the CLI's registry makes them.
#pragma once

#include <string>
#include <vector>

namespace driftlab {

/// Every method, in report order: kalman, kalman_rts, compensation, smoother, static.
const std::vector<std::string>& MethodNames();

struct CompareOptions {
  std::vector<std::string> methods = {"kalman", "compensation", "smoother"};
  /// The transient ends when the estimate stays within max(2 sigma_final, this) of its
  /// reference (the truth where known, else its own final value), deg/h.
  double transient_band_deg_per_h = 0.1;
};

}  // namespace driftlab
