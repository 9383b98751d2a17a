#include "driftlab/io/method_options.h"

#include <string>
#include <vector>

#include "driftlab/core/format.h"
#include "driftlab/core/units.h"

namespace driftlab::io {

void LoadKalmanOptions(YamlMap& m, KalmanOptions* o) {
  std::string s;
  if (m.GetEnum("mode", {"open_loop", "closed_loop"}, &s))
    o->mode = s == "open_loop" ? KalmanMode::kOpenLoop : KalmanMode::kClosedLoop;
  if (m.GetEnum("model", {"full", "paper"}, &s))
    o->model = s == "paper" ? ErrorModelKind::kPaper : ErrorModelKind::kFull;
  if (m.GetEnum("projection", {"full", "heading_only"}, &s))
    o->projection = s == "heading_only" ? DriftProjection::kHeadingOnly : DriftProjection::kFull;
  m.Get("accel_bias_states", &o->accel_bias_states);
  m.Get("propagation_interval_s", &o->propagation_interval_s, Range::Positive(60.0));
  m.Get("max_prediction_gap_s", &o->max_prediction_gap_s, Range::Positive(1.0e5));
  m.Get("gate_chi2", &o->gate_chi2, Range::NonNegative(1.0e6));
  m.Get("max_gate_lockout_s", &o->max_gate_lockout_s, Range::NonNegative(1.0e6));
  m.Get("history_interval_s", &o->history_interval_s, Range::NonNegative(1.0e5));
  m.Get("drift_sigma_deg_per_h", &o->drift_sigma_deg_per_h,
        Range::Positive(units::kMaxDriftDegPerH));
  m.Get("attitude_sigma_deg", &o->attitude_sigma_deg, Range::Positive(90.0));
  m.Get("heading_sigma_deg", &o->heading_sigma_deg, Range::Positive(180.0));
  m.Get("velocity_sigma_mps", &o->velocity_sigma_mps, Range::Positive(1000.0));
  m.Get("accel_bias_sigma_mps2", &o->accel_bias_sigma_mps2, Range::Positive(10.0));
  m.Get("arw_deg_per_sqrt_h", &o->arw_deg_per_sqrt_h, Range::NonNegative(100.0));
  m.Get("vrw_mps_per_sqrt_h", &o->vrw_mps_per_sqrt_h, Range::NonNegative(100.0));
  m.Get("drift_rw_deg_per_h_per_sqrt_h", &o->drift_rw_deg_per_h_per_sqrt_h,
        Range::NonNegative(1.0e4));
  m.Get("accel_bias_rw_mps2_per_sqrt_h", &o->accel_bias_rw_mps2_per_sqrt_h,
        Range::NonNegative(10.0));
  m.Get("gnss_sigma_v_mps", &o->gnss_sigma_v_mps, Range::NonNegative(100.0));
  if (m.GetEnum("feedback", {"auto", "all", "determined"}, &s))
    o->feedback = s == "all"          ? KalmanFeedback::kAll
                  : s == "determined" ? KalmanFeedback::kDetermined
                                      : KalmanFeedback::kAuto;
  m.Get("feedback_heading_sigma_deg", &o->feedback_heading_sigma_deg, Range::Positive(180.0));
  m.Get("feedback_drift_sigma_deg_per_h", &o->feedback_drift_sigma_deg_per_h,
        Range::Positive(units::kMaxDriftDegPerH));
  m.CheckUnknown();
}

void LoadCompensationOptions(YamlMap& m, CompensationOptions* o) {
  m.Get("k1_per_s", &o->k1_per_s, Range::Positive(10.0));
  if (m.Has("k2_per_m")) {
    double ignored = 0.0;
    m.Get("k2_per_m", &ignored);  // marks the key as read, so it is reported once, here
    m.Error("k2_per_m", "K2 = K1^2 / (2 g) is derived from k1_per_s (damping 0.707), not set");
  }
  std::string s = o->projection == DriftProjection::kHeadingOnly ? "heading_only" : "full";
  if (m.GetEnum("projection", {"full", "heading_only"}, &s))
    o->projection = s == "heading_only" ? DriftProjection::kHeadingOnly : DriftProjection::kFull;
  m.Get("settle_s", &o->settle_s, Range::NonNegative(1.0e5));
  m.Get("gnss_gap_s", &o->gnss_gap_s, Range::NonNegative(1.0e5));
  s = o->open_loop == OpenLoopFeedback::kZero     ? "zero"
      : o->open_loop == OpenLoopFeedback::kK1Zero ? "k1_zero"
                                                  : "hold";
  if (m.GetEnum("open_loop", {"hold", "zero", "k1_zero"}, &s)) {
    o->open_loop = s == "zero"      ? OpenLoopFeedback::kZero
                   : s == "k1_zero" ? OpenLoopFeedback::kK1Zero
                                    : OpenLoopFeedback::kHold;
  }
  m.Get("hold_tau_s", &o->hold_tau_s, Range::Positive(1.0e6));
  m.Get("batch_s", &o->batch_s, Range::Positive(1.0e5));
  m.Get("history_rate_hz", &o->history_rate_hz, Range::Closed(1.0e-3, 1000.0));
  s = o->history == CompensationHistory::kRaw ? "raw" : "running_mean";
  if (m.GetEnum("history", {"running_mean", "raw"}, &s))
    o->history = s == "raw" ? CompensationHistory::kRaw : CompensationHistory::kRunningMean;

  YamlMap mm = m.Child("manoeuvre");
  ManoeuvreOptions& d = o->manoeuvre;
  mm.Get("enabled", &d.enabled);
  mm.Get("turn_rate_on_deg_s", &d.turn_rate_on_deg_s, Range::Positive(1000.0));
  mm.Get("turn_rate_off_deg_s", &d.turn_rate_off_deg_s, Range::Positive(1000.0));
  mm.Get("horiz_accel_on_mps2", &d.horiz_accel_on_mps2, Range::Positive(1000.0));
  mm.Get("horiz_accel_off_mps2", &d.horiz_accel_off_mps2, Range::Positive(1000.0));
  mm.Get("filter_tau_s", &d.filter_tau_s, Range::NonNegative(1.0e4));
  mm.CheckUnknown();
  m.CheckUnknown();
}

void LoadSmootherOptions(YamlMap& m, SmootherOptions* o) {
  std::string s = o->formulation == SmootherFormulation::kLinear ? "linear" : "factor_graph";
  if (m.GetEnum("formulation", {"factor_graph", "linear"}, &s))
    o->formulation =
        s == "linear" ? SmootherFormulation::kLinear : SmootherFormulation::kFactorGraph;
  m.Get("node_interval_s", &o->node_interval_s, Range::NonNegative(3600.0));
  m.Get("use_gnss_position", &o->use_gnss_position);
  s = o->model == ErrorModelKind::kPaper ? "paper" : "full";
  if (m.GetEnum("model", {"full", "paper"}, &s))
    o->model = s == "paper" ? ErrorModelKind::kPaper : ErrorModelKind::kFull;
  s = o->projection == DriftProjection::kHeadingOnly ? "heading_only" : "full";
  if (m.GetEnum("projection", {"full", "heading_only"}, &s))
    o->projection = s == "heading_only" ? DriftProjection::kHeadingOnly : DriftProjection::kFull;
  m.Get("accel_bias_states", &o->accel_bias_states);
  s = o->process_noise == SmootherProcessNoise::kZero ? "zero" : "from_imu";
  if (m.GetEnum("process_noise", {"from_imu", "zero"}, &s))
    o->process_noise = s == "zero" ? SmootherProcessNoise::kZero : SmootherProcessNoise::kFromImu;
  m.Get("arw_deg_per_sqrt_h", &o->arw_deg_per_sqrt_h, Range::NonNegative(100.0));
  m.Get("vrw_mps_per_sqrt_h", &o->vrw_mps_per_sqrt_h, Range::NonNegative(100.0));
  m.Get("propagation_interval_s", &o->propagation_interval_s, Range::Positive(60.0));
  m.Get("max_prediction_gap_s", &o->max_prediction_gap_s, Range::Positive(1.0e5));

  m.Get("prior_velocity_sigma_mps", &o->prior_velocity_sigma_mps, Range::NonNegative(1000.0));
  m.Get("prior_tilt_sigma_deg", &o->prior_tilt_sigma_deg, Range::NonNegative(90.0));
  m.Get("prior_heading_sigma_deg", &o->prior_heading_sigma_deg, Range::NonNegative(180.0));
  m.Get("prior_drift_sigma_deg_per_h", &o->prior_drift_sigma_deg_per_h,
        Range::NonNegative(units::kMaxDriftDegPerH));
  m.Get("prior_accel_bias_sigma_mps2", &o->prior_accel_bias_sigma_mps2, Range::NonNegative(10.0));

  s = o->robust_loss == SmootherRobustLoss::kNone
          ? "none"
          : (o->robust_loss == SmootherRobustLoss::kCauchy ? "cauchy" : "huber");
  if (m.GetEnum("robust_loss", {"huber", "cauchy", "none"}, &s)) {
    o->robust_loss = s == "none"     ? SmootherRobustLoss::kNone
                     : s == "cauchy" ? SmootherRobustLoss::kCauchy
                                     : SmootherRobustLoss::kHuber;
  }
  m.Get("robust_loss_scale", &o->robust_loss_scale, Range::Positive(1.0e6));

  m.Get("max_iterations", &o->max_iterations, Range::Closed(1, 1000));
  m.Get("drift_tolerance_deg_per_h", &o->drift_tolerance_deg_per_h,
        Range::Positive(units::kMaxDriftDegPerH));
  m.Get("step_tolerance_sigma", &o->step_tolerance_sigma, Range::NonNegative(1.0e6));
  m.Get("max_attitude_step_deg", &o->max_attitude_step_deg, Range::NonNegative(180.0));

  s = o->covariance == SmootherCovariance::kElimination ? "elimination" : "ceres";
  if (m.GetEnum("covariance", {"ceres", "elimination"}, &s))
    o->covariance =
        s == "elimination" ? SmootherCovariance::kElimination : SmootherCovariance::kCeres;

  s = o->constancy_check == SmootherConstancyCheck::kAuto ? "auto"
      : o->constancy_check == SmootherConstancyCheck::kOn ? "on"
                                                          : "off";
  if (m.GetEnum("drift_constancy_check", {"auto", "on", "off"}, &s))
    o->constancy_check = s == "on"    ? SmootherConstancyCheck::kOn
                         : s == "off" ? SmootherConstancyCheck::kOff
                                      : SmootherConstancyCheck::kAuto;

  YamlMap sv = m.Child("solver");
  sv.Get("max_num_iterations", &o->solver.max_num_iterations, Range::Closed(1, 1.0e5));
  sv.Get("function_tolerance", &o->solver.function_tolerance, Range::NonNegative(1.0));
  sv.Get("gradient_tolerance", &o->solver.gradient_tolerance, Range::NonNegative(1.0));
  sv.Get("parameter_tolerance", &o->solver.parameter_tolerance, Range::NonNegative(1.0));
  sv.Get("initial_trust_region_radius", &o->solver.initial_trust_region_radius,
         Range::Positive(1.0e16));
  sv.Get("num_threads", &o->solver.num_threads, Range::Closed(1, 256));

  sv.CheckUnknown();
  m.CheckUnknown();
}

namespace {

const char* ModelName(ErrorModelKind k) { return k == ErrorModelKind::kPaper ? "paper" : "full"; }
const char* ProjectionName(DriftProjection p) {
  return p == DriftProjection::kHeadingOnly ? "heading_only" : "full";
}
const char* FeedbackName(KalmanFeedback f) {
  return f == KalmanFeedback::kAll          ? "all"
         : f == KalmanFeedback::kDetermined ? "determined"
                                            : "auto";
}

}  // namespace

YAML::Node KalmanOptionsYaml(const KalmanOptions& o) {
  YAML::Node n;
  n["mode"] = o.mode == KalmanMode::kOpenLoop ? "open_loop" : "closed_loop";
  n["model"] = ModelName(o.model);
  n["projection"] = ProjectionName(o.projection);
  n["accel_bias_states"] = o.accel_bias_states;
  n["propagation_interval_s"] = o.propagation_interval_s;
  n["max_prediction_gap_s"] = o.max_prediction_gap_s;
  n["gate_chi2"] = o.gate_chi2;
  n["max_gate_lockout_s"] = o.max_gate_lockout_s;
  n["history_interval_s"] = o.history_interval_s;
  n["drift_sigma_deg_per_h"] = o.drift_sigma_deg_per_h;
  n["attitude_sigma_deg"] = o.attitude_sigma_deg;
  n["heading_sigma_deg"] = o.heading_sigma_deg;
  n["velocity_sigma_mps"] = o.velocity_sigma_mps;
  n["accel_bias_sigma_mps2"] = o.accel_bias_sigma_mps2;
  n["arw_deg_per_sqrt_h"] = o.arw_deg_per_sqrt_h;
  n["vrw_mps_per_sqrt_h"] = o.vrw_mps_per_sqrt_h;
  n["drift_rw_deg_per_h_per_sqrt_h"] = o.drift_rw_deg_per_h_per_sqrt_h;
  n["accel_bias_rw_mps2_per_sqrt_h"] = o.accel_bias_rw_mps2_per_sqrt_h;
  n["gnss_sigma_v_mps"] = o.gnss_sigma_v_mps;
  n["feedback"] = FeedbackName(o.feedback);
  n["feedback_heading_sigma_deg"] = o.feedback_heading_sigma_deg;
  n["feedback_drift_sigma_deg_per_h"] = o.feedback_drift_sigma_deg_per_h;
  return n;
}

YAML::Node CompensationOptionsYaml(const CompensationOptions& o) {
  YAML::Node n;
  n["k1_per_s"] = o.k1_per_s;
  n["projection"] = ProjectionName(o.projection);
  n["settle_s"] = o.settle_s;
  n["gnss_gap_s"] = o.gnss_gap_s;
  n["open_loop"] = o.open_loop == OpenLoopFeedback::kZero     ? "zero"
                   : o.open_loop == OpenLoopFeedback::kK1Zero ? "k1_zero"
                                                              : "hold";
  n["hold_tau_s"] = o.hold_tau_s;
  n["batch_s"] = o.batch_s;
  n["history_rate_hz"] = o.history_rate_hz;
  n["history"] = o.history == CompensationHistory::kRaw ? "raw" : "running_mean";
  YAML::Node m;
  m["enabled"] = o.manoeuvre.enabled;
  m["turn_rate_on_deg_s"] = o.manoeuvre.turn_rate_on_deg_s;
  m["turn_rate_off_deg_s"] = o.manoeuvre.turn_rate_off_deg_s;
  m["horiz_accel_on_mps2"] = o.manoeuvre.horiz_accel_on_mps2;
  m["horiz_accel_off_mps2"] = o.manoeuvre.horiz_accel_off_mps2;
  m["filter_tau_s"] = o.manoeuvre.filter_tau_s;
  n["manoeuvre"] = m;
  return n;
}

YAML::Node SmootherOptionsYaml(const SmootherOptions& o) {
  YAML::Node n;
  n["formulation"] = o.formulation == SmootherFormulation::kLinear ? "linear" : "factor_graph";
  n["node_interval_s"] = o.node_interval_s;
  n["use_gnss_position"] = o.use_gnss_position;
  n["model"] = ModelName(o.model);
  n["projection"] = ProjectionName(o.projection);
  n["accel_bias_states"] = o.accel_bias_states;
  n["process_noise"] = o.process_noise == SmootherProcessNoise::kZero ? "zero" : "from_imu";
  n["arw_deg_per_sqrt_h"] = o.arw_deg_per_sqrt_h;
  n["vrw_mps_per_sqrt_h"] = o.vrw_mps_per_sqrt_h;
  n["propagation_interval_s"] = o.propagation_interval_s;
  n["max_prediction_gap_s"] = o.max_prediction_gap_s;
  n["prior_velocity_sigma_mps"] = o.prior_velocity_sigma_mps;
  n["prior_tilt_sigma_deg"] = o.prior_tilt_sigma_deg;
  n["prior_heading_sigma_deg"] = o.prior_heading_sigma_deg;
  n["prior_drift_sigma_deg_per_h"] = o.prior_drift_sigma_deg_per_h;
  n["prior_accel_bias_sigma_mps2"] = o.prior_accel_bias_sigma_mps2;
  n["robust_loss"] = o.robust_loss == SmootherRobustLoss::kNone     ? "none"
                     : o.robust_loss == SmootherRobustLoss::kCauchy ? "cauchy"
                                                                    : "huber";
  n["robust_loss_scale"] = o.robust_loss_scale;
  n["max_iterations"] = o.max_iterations;
  n["drift_tolerance_deg_per_h"] = o.drift_tolerance_deg_per_h;
  n["step_tolerance_sigma"] = o.step_tolerance_sigma;
  n["max_attitude_step_deg"] = o.max_attitude_step_deg;
  n["covariance"] = o.covariance == SmootherCovariance::kElimination ? "elimination" : "ceres";
  n["drift_constancy_check"] = o.constancy_check == SmootherConstancyCheck::kAuto ? "auto"
                               : o.constancy_check == SmootherConstancyCheck::kOn ? "on"
                                                                                  : "off";
  YAML::Node sv;
  sv["max_num_iterations"] = o.solver.max_num_iterations;
  sv["function_tolerance"] = o.solver.function_tolerance;
  sv["gradient_tolerance"] = o.solver.gradient_tolerance;
  sv["parameter_tolerance"] = o.solver.parameter_tolerance;
  sv["initial_trust_region_radius"] = o.solver.initial_trust_region_radius;
  sv["num_threads"] = o.solver.num_threads;
  n["solver"] = sv;
  return n;
}

namespace {

/// One option of a method that comes from the flight model: its key in the method's section,
/// the model's key, and the two fields. One table per method serves both the start values
/// (…OptionsFor) and the sources in summary.json (RecordMethodSources).
template <class Options>
struct Link {
  const char* option;
  const char* model_key;
  double Options::*option_field;
  double FlightModel::*model_field;
};

const std::vector<Link<KalmanOptions>>& KalmanLinks() {
  using K = KalmanOptions;
  using M = FlightModel;
  static const std::vector<Link<K>> links = {
      {"arw_deg_per_sqrt_h", "imu.arw_deg_per_sqrt_h", &K::arw_deg_per_sqrt_h,
       &M::arw_deg_per_sqrt_h},
      {"vrw_mps_per_sqrt_h", "imu.vrw_mps_per_sqrt_h", &K::vrw_mps_per_sqrt_h,
       &M::vrw_mps_per_sqrt_h},
      {"drift_sigma_deg_per_h", "imu.drift_sigma_deg_per_h", &K::drift_sigma_deg_per_h,
       &M::drift_sigma_deg_per_h},
      {"accel_bias_sigma_mps2", "imu.accel_bias_sigma_mps2", &K::accel_bias_sigma_mps2,
       &M::accel_bias_sigma_mps2},
      {"attitude_sigma_deg", "initial.attitude_sigma_deg", &K::attitude_sigma_deg,
       &M::attitude_sigma_deg},
      {"heading_sigma_deg", "initial.heading_sigma_deg", &K::heading_sigma_deg,
       &M::heading_sigma_deg},
      {"velocity_sigma_mps", "initial.velocity_sigma_mps", &K::velocity_sigma_mps,
       &M::velocity_sigma_mps},
  };
  return links;
}

const std::vector<Link<SmootherOptions>>& SmootherLinks() {
  using S = SmootherOptions;
  using M = FlightModel;
  static const std::vector<Link<S>> links = {
      {"arw_deg_per_sqrt_h", "imu.arw_deg_per_sqrt_h", &S::arw_deg_per_sqrt_h,
       &M::arw_deg_per_sqrt_h},
      {"vrw_mps_per_sqrt_h", "imu.vrw_mps_per_sqrt_h", &S::vrw_mps_per_sqrt_h,
       &M::vrw_mps_per_sqrt_h},
      {"prior_drift_sigma_deg_per_h", "imu.drift_sigma_deg_per_h", &S::prior_drift_sigma_deg_per_h,
       &M::drift_sigma_deg_per_h},
      {"prior_accel_bias_sigma_mps2", "imu.accel_bias_sigma_mps2", &S::prior_accel_bias_sigma_mps2,
       &M::accel_bias_sigma_mps2},
      {"prior_tilt_sigma_deg", "initial.attitude_sigma_deg", &S::prior_tilt_sigma_deg,
       &M::attitude_sigma_deg},
      {"prior_heading_sigma_deg", "initial.heading_sigma_deg", &S::prior_heading_sigma_deg,
       &M::heading_sigma_deg},
      {"prior_velocity_sigma_mps", "initial.velocity_sigma_mps", &S::prior_velocity_sigma_mps,
       &M::velocity_sigma_mps},
  };
  return links;
}

template <class Options>
Options From(const FlightModel& m, const std::vector<Link<Options>>& links) {
  Options o;
  for (const Link<Options>& l : links) o.*l.option_field = m.*l.model_field;
  return o;
}

template <class Options>
void Record(const YamlMap& section, const std::string& name, const Options& o,
            const std::vector<Link<Options>>& links, FlightModel* model) {
  for (const Link<Options>& l : links) {
    const std::string source = section.Has(l.option) ? name : model->SourceOf(l.model_key);
    model->entries.push_back(
        {name + "." + l.option, o.*l.option_field, source.empty() ? "default" : source});
    // A method's own value that differs from the flight model's holds for that method only:
    // the others run with the model's, which a user who declared it once per method may not see.
    if (section.Has(l.option) && o.*l.option_field != model->*l.model_field) {
      model->notes.push_back(
          Format("%s.%s: %g for %s only; the flight model's %s is %g and the "
                 "other methods use it (declare it there to use it in all)",
                 name.c_str(), l.option, o.*l.option_field, name.c_str(), l.model_key,
                 model->*l.model_field));
    }
  }
}

}  // namespace

KalmanOptions KalmanOptionsFor(const FlightModel& m) { return From(m, KalmanLinks()); }

SmootherOptions SmootherOptionsFor(const FlightModel& m) { return From(m, SmootherLinks()); }

namespace {

// accel_bias_states is a property of the error model, not of the flight model: on by default
// (every real unit has accelerometer biases), `false` in the method's section is the paper's
// 8-state model.
void RecordAccelBiasStates(const YamlMap& section, const std::string& name, bool on,
                           FlightModel* model) {
  model->entries.push_back({name + ".accel_bias_states", on ? 1.0 : 0.0,
                            section.Has("accel_bias_states") ? name : "default"});
}

}  // namespace

void RecordMethodSources(const YamlMap& section, const KalmanOptions& o, FlightModel* model) {
  Record(section, "kalman", o, KalmanLinks(), model);
  RecordAccelBiasStates(section, "kalman", o.accel_bias_states, model);
}

void RecordMethodSources(const YamlMap& section, const SmootherOptions& o, FlightModel* model) {
  Record(section, "smoother", o, SmootherLinks(), model);
  RecordAccelBiasStates(section, "smoother", o.accel_bias_states, model);
}

}  // namespace driftlab::io
