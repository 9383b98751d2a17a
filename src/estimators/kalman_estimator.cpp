#include "driftlab/estimators/kalman_estimator.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "driftlab/core/format.h"
#include "driftlab/core/input_error.h"
#include "driftlab/core/units.h"
#include "driftlab/estimators/kalman_track.h"
#include "driftlab/ins/stationary_detector.h"

namespace driftlab {

DriftEstimate KalmanEstimator::Run(const Flight& flight) {
  const auto wall0 = std::chrono::steady_clock::now();
  const KalmanOptions& o = options_;
  std::string why;
  if (!o.Validate(&why)) throw InputError(flight.config_path, "kalman: " + why);
  if (flight.imu.empty())
    throw InputError(flight.config_path, "kalman: the flight has no IMU data");

  const bool closed = o.mode == KalmanMode::kClosedLoop;
  KalmanTrack tr =
      closed ? RunKalmanClosedLoop(flight, o, smooth_) : RunKalmanOpenLoop(flight, o, smooth_);
  std::string diverged = KalmanDivergence(tr, o, smooth_);

  DriftEstimate e;
  e.method = name();
  const std::vector<Vec3>& d = smooth_ ? tr.drift_smooth_b : tr.drift_b;
  const std::vector<Vec3>& s = smooth_ ? tr.sigma_smooth_b : tr.sigma_b;
  const size_t N = tr.t_ns.size();
  const TimeNs step_ns = SecondsToNs(o.history_interval_s);
  TimeNs next_ns = tr.t_ns.empty() ? 0 : tr.t_ns.front();
  for (size_t k = 0; k < N; ++k) {
    if (tr.t_ns[k] < next_ns && k + 1 < N) continue;
    DriftHistorySample h;
    h.t_ns = tr.t_ns[k];
    h.drift_b = d[k];
    h.sigma_b = s[k];
    e.history.push_back(h);
    next_ns = tr.t_ns[k] + step_ns;
  }
  if (N > 0) {
    e.drift_b = d.back();
    e.sigma_b = s.back();
  }
  // The filter estimates every axis: a NaN here is an overflow, never "not estimated".
  const std::string failure = NumericalFailure(e, /*every_axis=*/true);
  if (!failure.empty()) throw std::runtime_error(name() + ": " + failure);

  EstimatorDiagnostics& dg = e.diagnostics;
  dg.gnss_epochs = tr.gnss_epochs;
  dg.updates = tr.updates;
  dg.rejected = tr.rejected;
  dg.innovations = std::move(tr.innovations);
  // Mean NIS of the gated updates (an update forced after a lock-out is far outside the gate
  // by construction and would swamp the consistency figure).
  double nis_sum = 0.0;
  long nis_n = 0;
  for (const InnovationSample& in : dg.innovations)
    if (in.used && !(in.nis > o.GateChi2())) {
      nis_sum += in.nis;
      ++nis_n;
    }
  const double nis_mean = nis_n > 0 ? nis_sum / nis_n : kNaN;
  long predictions = 0;
  double max_sigma_dv = 0.0;
  for (size_t k = 0; k < N; ++k) {
    predictions += tr.has_measurement[k] ? 0 : 1;
    max_sigma_dv = std::max(max_sigma_dv, tr.sigma_dv_mps[k].maxCoeff());
  }
  // Transient: the time after which the filtered estimate stays within 2 final sigmas of its
  // final value (the paper reports 10-20 min).
  const Vec3 final_f = N > 0 ? tr.drift_b.back() : Vec3::Constant(kNaN);
  const Vec3 sigma_f = N > 0 ? tr.sigma_b.back() : Vec3::Constant(kNaN);
  const Vec3 settle_s = SettlingTimeS(tr.t_ns, tr.drift_b, final_f, 2.0 * sigma_f);

  dg.figures = {{"closed_loop", closed ? 1.0 : 0.0},
                {"states", static_cast<double>(tr.P_final.rows())},
                {"epochs", static_cast<double>(N)},
                {"prediction_epochs", static_cast<double>(predictions)},
                {"nis_mean", nis_mean},
                {"max_abs_mismatch_mps", tr.max_abs_mismatch_mps},
                {"max_sigma_dv_mps", max_sigma_dv},
                {"transient_x_s", settle_s.x()},
                {"transient_y_s", settle_s.y()},
                {"transient_z_s", settle_s.z()}};
  if (o.accel_bias_states) {
    dg.figures.push_back({"accel_bias_x_mps2", tr.accel_bias_b.x()});
    dg.figures.push_back({"accel_bias_y_mps2", tr.accel_bias_b.y()});
    dg.figures.push_back(
        {"accel_bias_sigma_x_mps2", std::sqrt(tr.P_final(kAccelBiasX, kAccelBiasX))});
    dg.figures.push_back(
        {"accel_bias_sigma_y_mps2", std::sqrt(tr.P_final(kAccelBiasY, kAccelBiasY))});
  }
  if (!closed && tr.max_abs_mismatch_mps > 5.0)
    dg.notes.push_back(
        Format("open loop: the free-inertial velocity error reached %.1f m/s; the linearisation is "
               "strained (mode: closed_loop keeps it small)",
               tr.max_abs_mismatch_mps));
  if (tr.rejected > 0)
    dg.notes.push_back(Format("%ld of %ld GNSS epochs rejected by the chi-square gate", tr.rejected,
                              tr.gnss_epochs));
  dg.figures.push_back({"gate_lockout_updates", static_cast<double>(tr.forced_updates)});
  dg.figures.push_back({"zupt_updates", static_cast<double>(tr.zupt_updates)});
  dg.figures.push_back({"zupt_rejected", static_cast<double>(tr.zupt_rejected)});
  dg.figures.push_back({"vertical_drift_updates", static_cast<double>(tr.vertical_drift_updates)});
  if (closed) {
    dg.figures.push_back({"withheld_epochs", static_cast<double>(tr.withheld_epochs)});
    dg.figures.push_back({"feedback_restarted", tr.feedback_note.empty() ? 0.0 : 1.0});
  }
  if (!tr.feedback_note.empty()) dg.notes.push_back(tr.feedback_note);
  if (tr.zupt_updates + tr.zupt_rejected > 0)
    dg.notes.push_back(
        Format("stationary: %ld zero-velocity updates (%ld rejected by the gate) and "
               "%ld static drifts along the vertical",
               tr.zupt_updates, tr.zupt_rejected, tr.vertical_drift_updates));
  if (!closed && !DetectStationarySegments(flight).empty() && flight.stationary.zupt)
    dg.notes.push_back(
        "open loop: the stationary segments are not used (zero-velocity updates "
        "are made by the closed-loop filter only)");
  if (tr.forced_updates > 0)
    dg.notes.push_back(
        Format("%ld GNSS epochs taken ungated after %.3g s of consecutive "
               "rejections (max_gate_lockout_s): the INS had run away from the GNSS",
               tr.forced_updates, o.max_gate_lockout_s));
  if (smooth_)
    dg.notes.push_back(
        "kalman_rts: RTS-smoothed history; with constant drifts it is flat at the final "
        "filtered value");

  if (!diverged.empty()) {
    const Vec3 end_deg_per_h = e.drift_b * units::kRadPerSecToDegPerHour;
    dg.notes.push_back(
        Format("The filter diverged (%s): no estimate. It ended at %.0f / %.0f / %.0f "
               "deg/h.",
               diverged.c_str(), end_deg_per_h.x(), end_deg_per_h.y(), end_deg_per_h.z()));
    dg.figures.push_back({"diverged", 1.0});
    e.drift_b = e.sigma_b = Vec3::Constant(kNaN);
    for (DriftHistorySample& h : e.history) h.drift_b = h.sigma_b = Vec3::Constant(kNaN);
  }
  const Vec3 dh = e.drift_b * units::kRadPerSecToDegPerHour;
  const Vec3 sh = e.sigma_b * units::kRadPerSecToDegPerHour;
  e.summary = std::string(closed ? "closed-loop" : "open-loop") + " Kalman filter" +
              (smooth_ ? " + RTS" : "") + ", " + std::to_string(tr.P_final.rows()) + " states, " +
              std::to_string(tr.updates) + "/" + std::to_string(tr.gnss_epochs) +
              " GNSS epochs used\n" + Format("drift x %.4f +/- %.4f deg/h", dh.x(), sh.x()) +
              Format(", y %.4f +/- %.4f deg/h", dh.y(), sh.y()) +
              Format(", z %.4f +/- %.4f deg/h\n", dh.z(), sh.z()) +
              Format("transient (within 2 sigma of final): x %.0f s, y %.0f s, z %.0f s",
                     settle_s.x(), settle_s.y(), settle_s.z()) +
              Format("; mean NIS %.2f (2 expected)", nis_mean);
  if (!diverged.empty()) e.summary += "\nDIVERGED (" + diverged + "): no estimate";
  e.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return e;
}

}  // namespace driftlab
