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

void LoadSmootherOptions(io::YamlMap& m, SmootherOptions* o) {
  std::string s = o->model == ErrorModelKind::kPaper ? "paper" : "full";
  if (m.GetEnum("model", {"full", "paper"}, &s))
    o->model = s == "paper" ? ErrorModelKind::kPaper : ErrorModelKind::kFull;
  s = o->projection == DriftProjection::kHeadingOnly ? "heading_only" : "full";
  if (m.GetEnum("projection", {"full", "heading_only"}, &s))
    o->projection = s == "heading_only" ? DriftProjection::kHeadingOnly : DriftProjection::kFull;
  m.Get("accel_bias_states", &o->accel_bias_states);
  s = o->process_noise == SmootherProcessNoise::kZero ? "zero" : "from_imu";
  if (m.GetEnum("process_noise", {"from_imu", "zero"}, &s))
    o->process_noise = s == "zero" ? SmootherProcessNoise::kZero : SmootherProcessNoise::kFromImu;
  m.Get("arw_deg_per_sqrt_h", &o->arw_deg_per_sqrt_h, io::Range::NonNegative(100.0));
  m.Get("vrw_mps_per_sqrt_h", &o->vrw_mps_per_sqrt_h, io::Range::NonNegative(100.0));
  m.Get("propagation_interval_s", &o->propagation_interval_s, io::Range::Positive(60.0));
  m.Get("max_prediction_gap_s", &o->max_prediction_gap_s, io::Range::Positive(1.0e5));

  m.Get("prior_velocity_sigma_mps", &o->prior_velocity_sigma_mps, io::Range::NonNegative(1000.0));
  m.Get("prior_tilt_sigma_deg", &o->prior_tilt_sigma_deg, io::Range::NonNegative(90.0));
  m.Get("prior_heading_sigma_deg", &o->prior_heading_sigma_deg, io::Range::NonNegative(180.0));
  m.Get("prior_drift_sigma_deg_per_h", &o->prior_drift_sigma_deg_per_h,
        io::Range::NonNegative(units::kMaxDriftDegPerH));
  m.Get("prior_accel_bias_sigma_mps2", &o->prior_accel_bias_sigma_mps2,
        io::Range::NonNegative(10.0));

  s = o->robust_loss == SmootherRobustLoss::kNone
          ? "none"
          : (o->robust_loss == SmootherRobustLoss::kCauchy ? "cauchy" : "huber");
  if (m.GetEnum("robust_loss", {"huber", "cauchy", "none"}, &s)) {
    o->robust_loss = s == "none"     ? SmootherRobustLoss::kNone
                     : s == "cauchy" ? SmootherRobustLoss::kCauchy
                                     : SmootherRobustLoss::kHuber;
  }
  m.Get("robust_loss_scale", &o->robust_loss_scale, io::Range::Positive(1.0e6));

  m.Get("max_iterations", &o->max_iterations, io::Range::Closed(1, 1000));
  m.Get("drift_tolerance_deg_per_h", &o->drift_tolerance_deg_per_h,
        io::Range::Positive(units::kMaxDriftDegPerH));
  m.Get("step_tolerance_sigma", &o->step_tolerance_sigma, io::Range::NonNegative(1.0e6));
  m.Get("max_attitude_step_deg", &o->max_attitude_step_deg, io::Range::NonNegative(180.0));

  s = o->covariance == SmootherCovariance::kElimination ? "elimination" : "ceres";
  if (m.GetEnum("covariance", {"ceres", "elimination"}, &s))
    o->covariance =
        s == "elimination" ? SmootherCovariance::kElimination : SmootherCovariance::kCeres;

  io::YamlMap sv = m.Child("solver");
  sv.Get("max_num_iterations", &o->solver.max_num_iterations, io::Range::Closed(1, 1.0e5));
  sv.Get("function_tolerance", &o->solver.function_tolerance, io::Range::NonNegative(1.0));
  sv.Get("gradient_tolerance", &o->solver.gradient_tolerance, io::Range::NonNegative(1.0));
  sv.Get("parameter_tolerance", &o->solver.parameter_tolerance, io::Range::NonNegative(1.0));
  sv.Get("initial_trust_region_radius", &o->solver.initial_trust_region_radius,
         io::Range::Positive(1.0e16));
  sv.Get("num_threads", &o->solver.num_threads, io::Range::Closed(1, 256));

  sv.CheckUnknown();
  m.CheckUnknown();
}

}  // namespace driftlab
