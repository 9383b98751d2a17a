// The GNSS latency from the data (`gnss.latency_s: auto`). A receiver reports the velocity of
// time t at t + latency; a filter that takes it at the logging time sees innovations of about
// latency x acceleration. The closed-loop Kalman filter's innovations are the prediction-error
// decomposition of the likelihood of the GNSS data, so J(tau) = sum of NIS over the epochs is
// -2 log L(tau) up to a term that hardly depends on tau: the latency is the minimum of J, found on
// a grid and refined with a parabola, and its sigma is sqrt(2 / J''). A NIS is capped at the
// gate so that epochs entering or leaving the gate do not make J jump.
#pragma once

#include <string>
#include <vector>

#include "driftlab/core/flight.h"
#include "driftlab/estimators/kalman_options.h"

namespace driftlab {

struct LatencyEstimate {
  bool ok = false;         ///< false: not determined (reason says why)
  double latency_s = 0.0;  ///< at the minimum
  double sigma_s = 0.0;
  double nis_mean_at_zero = 0.0, nis_mean_at_estimate = 0.0;
  int runs = 0;  ///< filter runs it took
  std::string reason;
};

/// The search range of the latency, s.
inline constexpr double kLatencyMinS = -0.5, kLatencyMaxS = 1.5;

/// `flight` holds its GNSS at the logging time (latency 0); `all_gnss` every GNSS epoch of the
/// log (the span of the flight is taken again at each latency).
LatencyEstimate EstimateGnssLatency(const Flight& flight, const std::vector<GnssSample>& all_gnss,
                                    const KalmanOptions& kalman);

/// Set the flight's GNSS to the epochs of `all_gnss` whose time of validity t_log - latency lies
/// inside the IMU span, sorted.
void ApplyGnssLatency(Flight* flight, const std::vector<GnssSample>& all_gnss, double latency_s);

}  // namespace driftlab
