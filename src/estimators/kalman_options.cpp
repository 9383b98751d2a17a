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
  if (!(feedback_heading_sigma_deg > 0.0 && feedback_heading_sigma_deg <= 180.0))
    return fail("feedback_heading_sigma_deg must be in (0, 180]");
  if (!(feedback_drift_sigma_deg_per_h > 0.0 &&
        feedback_drift_sigma_deg_per_h <= units::kMaxDriftDegPerH))
    return fail("feedback_drift_sigma_deg_per_h must be in (0, 1e5]");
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

}  // namespace driftlab
