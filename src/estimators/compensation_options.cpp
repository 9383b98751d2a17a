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

void LoadCompensationOptions(io::YamlMap& m, CompensationOptions* o) {
  m.Get("k1_per_s", &o->k1_per_s, io::Range::Positive(10.0));
  if (m.Has("k2_per_m")) {
    double ignored = 0.0;
    m.Get("k2_per_m", &ignored);  // marks the key as read, so it is reported once, here
    m.Error("k2_per_m", "K2 = K1^2 / (2 g) is derived from k1_per_s (damping 0.707), not set");
  }
  std::string s = o->projection == DriftProjection::kHeadingOnly ? "heading_only" : "full";
  if (m.GetEnum("projection", {"full", "heading_only"}, &s))
    o->projection = s == "heading_only" ? DriftProjection::kHeadingOnly : DriftProjection::kFull;
  m.Get("settle_s", &o->settle_s, io::Range::NonNegative(1.0e5));
  m.Get("gnss_gap_s", &o->gnss_gap_s, io::Range::NonNegative(1.0e5));
  s = o->open_loop == OpenLoopFeedback::kZero     ? "zero"
      : o->open_loop == OpenLoopFeedback::kK1Zero ? "k1_zero"
                                                  : "hold";
  if (m.GetEnum("open_loop", {"hold", "zero", "k1_zero"}, &s)) {
    o->open_loop = s == "zero"      ? OpenLoopFeedback::kZero
                   : s == "k1_zero" ? OpenLoopFeedback::kK1Zero
                                    : OpenLoopFeedback::kHold;
  }
  m.Get("hold_tau_s", &o->hold_tau_s, io::Range::Positive(1.0e6));
  m.Get("batch_s", &o->batch_s, io::Range::Positive(1.0e5));
  m.Get("history_rate_hz", &o->history_rate_hz, io::Range::Closed(1.0e-3, 1000.0));
  s = o->history == CompensationHistory::kRaw ? "raw" : "running_mean";
  if (m.GetEnum("history", {"running_mean", "raw"}, &s))
    o->history = s == "raw" ? CompensationHistory::kRaw : CompensationHistory::kRunningMean;

  io::YamlMap mm = m.Child("manoeuvre");
  ManoeuvreOptions& d = o->manoeuvre;
  mm.Get("enabled", &d.enabled);
  mm.Get("turn_rate_on_deg_s", &d.turn_rate_on_deg_s, io::Range::Positive(1000.0));
  mm.Get("turn_rate_off_deg_s", &d.turn_rate_off_deg_s, io::Range::Positive(1000.0));
  mm.Get("horiz_accel_on_mps2", &d.horiz_accel_on_mps2, io::Range::Positive(1000.0));
  mm.Get("horiz_accel_off_mps2", &d.horiz_accel_off_mps2, io::Range::Positive(1000.0));
  mm.Get("filter_tau_s", &d.filter_tau_s, io::Range::NonNegative(1.0e4));
  mm.CheckUnknown();
  m.CheckUnknown();
}

}  // namespace driftlab
