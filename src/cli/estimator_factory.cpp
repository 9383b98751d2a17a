#include "estimator_factory.h"

#include <algorithm>

#include "driftlab/core/input_error.h"
#include "driftlab/estimators/compensation_estimator.h"
#include "driftlab/estimators/kalman_estimator.h"
#include "driftlab/estimators/static_estimator.h"
#if DRIFTLAB_HAVE_SOLVERS
#include "driftlab/solvers/smoother_estimator.h"
#endif

namespace driftlab::cli {

const std::vector<std::string>& KnownMethods() { return MethodNames(); }

std::unique_ptr<DriftEstimator> MakeEstimator(const std::string& method,
                                              const io::FlightSetup& setup) {
  if (method == "kalman") return std::make_unique<KalmanEstimator>(setup.kalman, false);
  if (method == "kalman_rts") return std::make_unique<KalmanEstimator>(setup.kalman, true);
  if (method == "compensation") return std::make_unique<CompensationEstimator>(setup.compensation);
  if (method == "static") return std::make_unique<StaticEstimator>();
#if DRIFTLAB_HAVE_SOLVERS
  if (method == "smoother") return std::make_unique<solvers::SmootherEstimator>(setup.smoother);
#endif
  std::string known;
  for (const auto& m : KnownMethods()) known += (known.empty() ? "" : "|") + m;
  throw InputError("--method",
                   "unknown or unavailable method '" + method + "' (expected " + known + ")");
}

void CheckMethodList(const std::vector<std::string>& methods, const std::string& where) {
  if (methods.empty()) throw InputError(where, "expected at least one method");
  std::string known;
  for (const std::string& k : KnownMethods()) known += (known.empty() ? "" : "|") + k;
  for (size_t i = 0; i < methods.size(); ++i) {
    const std::string& m = methods[i];
    if (std::find(KnownMethods().begin(), KnownMethods().end(), m) == KnownMethods().end())
      throw InputError(where, "unknown method " + QuoteForMessage(m) + " (expected " + known + ")");
    for (size_t k = 0; k < i; ++k)
      if (methods[k] == m) throw InputError(where, "method '" + m + "' is named twice");
  }
}

}  // namespace driftlab::cli
