#include "estimator_factory.h"

#include "driftlab/estimators/compensation_estimator.h"
#include "driftlab/estimators/kalman_estimator.h"
#include "driftlab/io/input_error.h"
#if DRIFTLAB_HAVE_SOLVERS
#include "driftlab/solvers/smoother_estimator.h"
#endif

namespace driftlab::cli {

const std::vector<std::string>& KnownMethods() {
  static const std::vector<std::string> kMethods = {"kalman", "kalman_rts", "compensation",
                                                    "smoother"};
  return kMethods;
}

std::unique_ptr<DriftEstimator> MakeEstimator(const std::string& method) {
  if (method == "kalman") return std::make_unique<KalmanEstimator>(/*smooth=*/false);
  if (method == "kalman_rts") return std::make_unique<KalmanEstimator>(/*smooth=*/true);
  if (method == "compensation") return std::make_unique<CompensationEstimator>();
#if DRIFTLAB_HAVE_SOLVERS
  if (method == "smoother") return std::make_unique<solvers::SmootherEstimator>();
#endif
  std::string known;
  for (const auto& m : KnownMethods()) known += (known.empty() ? "" : "|") + m;
  throw InputError("--method",
                   "unknown or unavailable method '" + method + "' (expected " + known + ")");
}

}  // namespace driftlab::cli
