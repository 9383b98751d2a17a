#include "driftlab/core/flight_span.h"

#include <algorithm>

#include "driftlab/core/format.h"

namespace driftlab {

namespace {

/// The elements of v whose time (by `time_of`) is in (from_ns, to_ns].
template <class T, class TimeOf>
std::vector<T> Span(const std::vector<T>& v, TimeNs from_ns, TimeNs to_ns, TimeOf time_of) {
  auto first = std::upper_bound(v.begin(), v.end(), from_ns,
                                [&](TimeNs t, const T& x) { return t < time_of(x); });
  auto last =
      std::upper_bound(first, v.end(), to_ns, [&](TimeNs t, const T& x) { return t < time_of(x); });
  return std::vector<T>(first, last);
}

}  // namespace

Flight FlightSpan(const Flight& flight, const NavState& initial, TimeNs to_ns) {
  Flight f;
  f.name =
      Format("%s [%.0f-%.0f s]", flight.name.c_str(), DtSeconds(flight.initial.t_ns, initial.t_ns),
             DtSeconds(flight.initial.t_ns, to_ns));
  f.config_path = flight.config_path;
  f.input_files = flight.input_files;
  f.imu = Span(flight.imu, initial.t_ns, to_ns, [](const ImuSample& s) { return s.t_ns; });
  f.gnss = Span(flight.gnss, initial.t_ns, to_ns, [](const GnssSample& s) { return s.t_ns; });
  f.truth = Span(flight.truth, initial.t_ns, to_ns, [](const NavState& s) { return s.t_ns; });
  f.truth_drift_b = flight.truth_drift_b;
  f.initial = initial;
  f.gnss_latency_s = flight.gnss_latency_s;
  f.gnss_latency_sigma_s = flight.gnss_latency_sigma_s;
  f.gnss_latency_source = flight.gnss_latency_source;
  f.ins = flight.ins;
  f.stationary = flight.stationary;
  f.model = flight.model;
  f.onboard_gyro_bias = flight.onboard_gyro_bias;
  f.warnings = flight.warnings;
  return f;
}

}  // namespace driftlab
