#include "driftlab/estimators/kalman_options.h"

#include <cmath>
#include <limits>

#include "driftlab/core/units.h"

namespace driftlab {

ErrorModelOptions KalmanOptions::ErrorModel() const {
  ErrorModelOptions m;
  m.kind = model;
  m.projection = projection;
  m.accel_bias_states = accel_bias_states;
  m.arw_rad_per_sqrt_s = arw_deg_per_sqrt_h * units::kDegPerSqrtHourToRadPerSqrtSec;
  m.vrw_mps_per_sqrt_s = vrw_mps_per_sqrt_h * units::kMpsPerSqrtHourToMpsPerSqrtSec;
  // (deg/h)/sqrt(h) -> (rad/s)/sqrt(s): deg/h -> rad/s, and 1/sqrt(h) = 1/60 1/sqrt(s).
  m.drift_rw_rad_per_s_sqrt_s =
      drift_rw_deg_per_h_per_sqrt_h * units::kDegPerHourToRadPerSec / 60.0;
  m.accel_bias_rw_mps2_sqrt_s = accel_bias_rw_mps2_per_sqrt_h / 60.0;
  return m;
}

ErrMat KalmanOptions::InitialCovariance() const {
  const int n = accel_bias_states ? kMaxStates : kNumBaseStates;
  ErrMat P = ErrMat::Zero(n, n);
  const double v2 = velocity_sigma_mps * velocity_sigma_mps;
  const double a = attitude_sigma_deg * units::kDegToRad;
  const double h = heading_sigma_deg * units::kDegToRad;
  const double d = drift_sigma_deg_per_h * units::kDegPerHourToRadPerSec;
  P(kDVE, kDVE) = P(kDVN, kDVN) = v2;
  P(kPhiE, kPhiE) = P(kPhiN, kPhiN) = a * a;
  P(kPhiU, kPhiU) = h * h;
  for (int i = kDriftX; i <= kDriftZ; ++i) P(i, i) = d * d;
  if (accel_bias_states) {
    const double b2 = accel_bias_sigma_mps2 * accel_bias_sigma_mps2;
    P(kAccelBiasX, kAccelBiasX) = P(kAccelBiasY, kAccelBiasY) = b2;
  }
  return P;
}

double KalmanOptions::GateChi2() const {
  return gate_chi2 > 0.0 ? gate_chi2 : std::numeric_limits<double>::infinity();
}

bool KalmanOptions::Validate(std::string* why) const {
  auto fail = [why](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  auto finite = [](double x) { return std::isfinite(x); };
  if (!(propagation_interval_s > 0.0 && finite(propagation_interval_s)))
    return fail("propagation_interval_s must be > 0");
  if (!(max_prediction_gap_s > 0.0 && finite(max_prediction_gap_s)))
    return fail("max_prediction_gap_s must be > 0");
  if (!(gate_chi2 >= 0.0)) return fail("gate_chi2 must be >= 0 (0 disables the gate)");
  if (!(max_gate_lockout_s >= 0.0 && finite(max_gate_lockout_s)))
    return fail("max_gate_lockout_s must be >= 0 (0: never take a measurement ungated)");
  if (!(history_interval_s >= 0.0 && finite(history_interval_s)))
    return fail("history_interval_s must be >= 0");
  const double positive[] = {drift_sigma_deg_per_h, attitude_sigma_deg, heading_sigma_deg,
                             velocity_sigma_mps, accel_bias_sigma_mps2};
  for (double x : positive)
    if (!(x > 0.0 && x <= units::kMaxDriftDegPerH))
      return fail(
          "initial sigmas (drift_sigma_deg_per_h, attitude_sigma_deg, heading_sigma_deg, "
          "velocity_sigma_mps, accel_bias_sigma_mps2) must be in (0, 1e5]");
  const double nonneg[] = {arw_deg_per_sqrt_h, vrw_mps_per_sqrt_h, drift_rw_deg_per_h_per_sqrt_h,
                           accel_bias_rw_mps2_per_sqrt_h, gnss_sigma_v_mps};
  for (double x : nonneg)
    if (!(x >= 0.0 && x <= 1.0e4))
      return fail(
          "noise densities (arw_deg_per_sqrt_h, vrw_mps_per_sqrt_h, "
          "drift_rw_deg_per_h_per_sqrt_h, accel_bias_rw_mps2_per_sqrt_h) and gnss_sigma_v_mps "
          "must be in [0, 1e4]");
  return true;
}

void LoadKalmanOptions(io::YamlMap& m, KalmanOptions* o) {
  std::string s;
  if (m.GetEnum("mode", {"open_loop", "closed_loop"}, &s))
    o->mode = s == "open_loop" ? KalmanMode::kOpenLoop : KalmanMode::kClosedLoop;
  if (m.GetEnum("model", {"full", "paper"}, &s))
    o->model = s == "paper" ? ErrorModelKind::kPaper : ErrorModelKind::kFull;
  if (m.GetEnum("projection", {"full", "heading_only"}, &s))
    o->projection = s == "heading_only" ? DriftProjection::kHeadingOnly : DriftProjection::kFull;
  m.Get("accel_bias_states", &o->accel_bias_states);
  m.Get("propagation_interval_s", &o->propagation_interval_s, io::Range::Positive(60.0));
  m.Get("max_prediction_gap_s", &o->max_prediction_gap_s, io::Range::Positive(1.0e5));
  m.Get("gate_chi2", &o->gate_chi2, io::Range::NonNegative(1.0e6));
  m.Get("max_gate_lockout_s", &o->max_gate_lockout_s, io::Range::NonNegative(1.0e6));
  m.Get("history_interval_s", &o->history_interval_s, io::Range::NonNegative(1.0e5));
  m.Get("drift_sigma_deg_per_h", &o->drift_sigma_deg_per_h,
        io::Range::Positive(units::kMaxDriftDegPerH));
  m.Get("attitude_sigma_deg", &o->attitude_sigma_deg, io::Range::Positive(90.0));
  m.Get("heading_sigma_deg", &o->heading_sigma_deg, io::Range::Positive(180.0));
  m.Get("velocity_sigma_mps", &o->velocity_sigma_mps, io::Range::Positive(1000.0));
  m.Get("accel_bias_sigma_mps2", &o->accel_bias_sigma_mps2, io::Range::Positive(10.0));
  m.Get("arw_deg_per_sqrt_h", &o->arw_deg_per_sqrt_h, io::Range::NonNegative(100.0));
  m.Get("vrw_mps_per_sqrt_h", &o->vrw_mps_per_sqrt_h, io::Range::NonNegative(100.0));
  m.Get("drift_rw_deg_per_h_per_sqrt_h", &o->drift_rw_deg_per_h_per_sqrt_h,
        io::Range::NonNegative(1.0e4));
  m.Get("accel_bias_rw_mps2_per_sqrt_h", &o->accel_bias_rw_mps2_per_sqrt_h,
        io::Range::NonNegative(10.0));
  m.Get("gnss_sigma_v_mps", &o->gnss_sigma_v_mps, io::Range::NonNegative(100.0));
  m.CheckUnknown();
}

}  // namespace driftlab
