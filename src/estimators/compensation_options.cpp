#include "driftlab/estimators/compensation_options.h"

#include <cmath>

#include "driftlab/core/units.h"

namespace driftlab {

namespace {

bool NonNegative(double v) { return std::isfinite(v) && v >= 0.0; }
bool Positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

bool CompensationOptions::Validate(std::string* why) const {
  if (!Positive(k1_per_s)) return *why = "compensation.k1_per_s must be > 0", false;
  if (!NonNegative(settle_s)) return *why = "compensation.settle_s must be >= 0", false;
  if (!NonNegative(gnss_gap_s))
    return *why = "compensation.gnss_gap_s must be >= 0 (0 = automatic)", false;
  if (!Positive(hold_tau_s)) return *why = "compensation.hold_tau_s must be > 0", false;
  if (!Positive(batch_s)) return *why = "compensation.batch_s must be > 0", false;
  if (!Positive(history_rate_hz)) return *why = "compensation.history_rate_hz must be > 0", false;
  const ManoeuvreOptions& m = manoeuvre;
  if (!(Positive(m.turn_rate_on_deg_s) && Positive(m.turn_rate_off_deg_s) &&
        Positive(m.horiz_accel_on_mps2) && Positive(m.horiz_accel_off_mps2)))
    return *why = "compensation.manoeuvre thresholds must be > 0", false;
  if (m.turn_rate_off_deg_s > m.turn_rate_on_deg_s)
    return *why = "compensation.manoeuvre.turn_rate_off_deg_s must be <= turn_rate_on_deg_s", false;
  if (m.horiz_accel_off_mps2 > m.horiz_accel_on_mps2)
    return *why = "compensation.manoeuvre.horiz_accel_off_mps2 must be <= horiz_accel_on_mps2",
           false;
  if (!NonNegative(m.filter_tau_s))
    return *why = "compensation.manoeuvre.filter_tau_s must be >= 0", false;
  return true;
}

}  // namespace driftlab
