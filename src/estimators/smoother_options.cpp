#include "driftlab/estimators/smoother_options.h"

#include <cmath>

#include "driftlab/core/units.h"

namespace driftlab {

ErrorModelOptions SmootherOptions::ErrorModel() const {
  ErrorModelOptions m;
  m.kind = model;
  m.projection = projection;
  m.accel_bias_states = accel_bias_states;
  if (process_noise == SmootherProcessNoise::kFromImu) {
    m.arw_rad_per_sqrt_s = arw_deg_per_sqrt_h * units::kDegPerSqrtHourToRadPerSqrtSec;
    m.vrw_mps_per_sqrt_s = vrw_mps_per_sqrt_h * units::kMpsPerSqrtHourToMpsPerSqrtSec;
  }
  // The smoother's drifts (and accelerometer biases) are one constant block: no random walk.
  m.drift_rw_rad_per_s_sqrt_s = 0.0;
  m.accel_bias_rw_mps2_sqrt_s = 0.0;
  return m;
}

namespace {

bool NonNegative(double v) { return std::isfinite(v) && v >= 0.0; }
bool Positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

bool SmootherOptions::Validate(std::string* why) const {
  if (process_noise == SmootherProcessNoise::kFromImu &&
      !(Positive(arw_deg_per_sqrt_h) && Positive(vrw_mps_per_sqrt_h))) {
    // Q_k^-1/2 weights the dynamics factors: every error state needs some noise.
    return *why =
               "smoother: process_noise from_imu needs arw_deg_per_sqrt_h > 0 and "
               "vrw_mps_per_sqrt_h > 0 (or use process_noise: zero)",
           false;
  }
  if (!Positive(propagation_interval_s))
    return *why = "smoother.propagation_interval_s must be > 0", false;
  if (!NonNegative(node_interval_s))
    return *why = "smoother.node_interval_s must be >= 0 (0 = a node at every GNSS epoch)", false;
  if (!Positive(max_prediction_gap_s))
    return *why = "smoother.max_prediction_gap_s must be > 0", false;
  if (!(NonNegative(prior_velocity_sigma_mps) && NonNegative(prior_tilt_sigma_deg) &&
        NonNegative(prior_heading_sigma_deg) && NonNegative(prior_drift_sigma_deg_per_h) &&
        NonNegative(prior_accel_bias_sigma_mps2)))
    return *why = "smoother: prior sigmas must be >= 0 (0 = no prior)", false;
  if (robust_loss != SmootherRobustLoss::kNone && !Positive(robust_loss_scale))
    return *why = "smoother.robust_loss_scale must be > 0", false;
  if (max_iterations < 1) return *why = "smoother.max_iterations must be >= 1", false;
  if (!Positive(drift_tolerance_deg_per_h))
    return *why = "smoother.drift_tolerance_deg_per_h must be > 0", false;
  if (!NonNegative(step_tolerance_sigma))
    return *why = "smoother.step_tolerance_sigma must be >= 0", false;
  if (!NonNegative(max_attitude_step_deg))
    return *why = "smoother.max_attitude_step_deg must be >= 0 (0 = no trust region)", false;
  if (solver.max_num_iterations < 1)
    return *why = "smoother.solver.max_num_iterations must be >= 1", false;
  if (!(NonNegative(solver.function_tolerance) && NonNegative(solver.gradient_tolerance) &&
        NonNegative(solver.parameter_tolerance)))
    return *why = "smoother.solver tolerances must be >= 0", false;
  if (!Positive(solver.initial_trust_region_radius))
    return *why = "smoother.solver.initial_trust_region_radius must be > 0", false;
  if (solver.num_threads < 1) return *why = "smoother.solver.num_threads must be >= 1", false;

  return true;
}

}  // namespace driftlab
