// Closed loop: the filter drives the mechanization (InsObserver), feeds every estimate back and
// resets the error state (see kalman_track.h for the feedback and its signs).
#include <cmath>
#include <limits>

#include "driftlab/core/earth.h"
#include "driftlab/core/format.h"
#include "driftlab/core/units.h"
#include "driftlab/estimators/kalman_rts.h"
#include "driftlab/estimators/kalman_track.h"
#include "driftlab/estimators/kalman_update.h"
#include "driftlab/estimators/static_estimator.h"
#include "driftlab/ins/ins_runner.h"
#include "driftlab/ins/linearized_flight.h"
#include "driftlab/ins/stationary_detector.h"

namespace driftlab {
namespace {

/// An estimate this many sigmas from zero is determined, whatever its sigma (FeedbackOf).
constexpr double kSignificantSigmas = 3.0;

class ClosedLoopFilter : public InsObserver {
 public:
  ClosedLoopFilter(const Flight& f, const KalmanOptions& o, bool smooth, KalmanTrack* out)
      : flight_(f),
        opt_(o),
        smooth_(smooth),
        out_(out),
        n_(o.ErrorModel().num_states()),
        heading_limit2_(std::pow(units::DegToRad(o.feedback_heading_sigma_deg), 2)),
        drift_limit2_(std::pow(units::DegPerHourToRadPerSec(o.feedback_drift_sigma_deg_per_h), 2)),
        prop_(o.ErrorModel(), o.propagation_interval_s),
        gate_(o.GateChi2(), o.max_gate_lockout_s),
        history_(n_) {
    if (f.stationary.zupt) {
      segments_ = DetectStationarySegments(f);
      for (const StationarySegment& sg : segments_)
        segment_drift_.push_back(EstimateStaticSegment(f, sg.from_ns, sg.to_ns));
      segment_used_.assign(segments_.size(), false);
      vertical_b_.assign(segments_.size(), Vec3::UnitZ());
    }
    x_ = ErrVec::Zero(n_);
    x_filt_last_ = x_;
    P_ = P0_ = o.InitialCovariance();
    prev_ns_ = last_epoch_ns_ = f.initial.t_ns;
    // RunInertial skips GNSS at or before the initial time; so do we.
    while (next_gnss_ < f.gnss.size() && f.gnss[next_gnss_].t_ns <= f.initial.t_ns) ++next_gnss_;
    const size_t reserve = f.gnss.size() + 16;
    out_->t_ns.reserve(reserve);
    out_->drift_b.reserve(reserve);
    out_->sigma_b.reserve(reserve);
    out_->has_measurement.reserve(reserve);
    out_->sigma_dv_mps.reserve(reserve);
    out_->sigma_phi_rad.reserve(reserve);
    if (smooth_) drift_before_.reserve(reserve);
  }

  void OnImu(Strapdown& ins, const ImuSample& s) override {
    prop_.AddImuStep(ins, DtSeconds(prev_ns_, s.t_ns));
    prev_ns_ = s.t_ns;
    if (!segments_.empty() && InSegment(segments_, s.t_ns) &&
        DtSeconds(last_zupt_ns_, s.t_ns) >= flight_.stationary.zupt_interval_s - 1e-9) {
      Epoch(ins, s.t_ns, nullptr, nullptr, /*zupt=*/true);
      last_zupt_ns_ = s.t_ns;
      return;
    }
    if (PredictionEpochDue(flight_, next_gnss_, last_epoch_ns_, s.t_ns, opt_.max_prediction_gap_s))
      Epoch(ins, s.t_ns, nullptr, nullptr);
  }

  void OnGnss(Strapdown& ins, const GnssSample& g, const NavState& at) override {
    Epoch(ins, g.t_ns, &g, &at);
    ++next_gnss_;
  }

  void Finish() {
    KalmanTrack& tr = *out_;
    tr.x_final = x_filt_last_;
    tr.P_final = P_;
    if (n_ == kMaxStates) {
      tr.accel_bias_b = accel_bias_total_b_;
      tr.accel_bias_b.head<2>() += x_.segment<2>(kAccelBiasX);
    }
    if (!smooth_ || history_.empty()) return;
    tr.drift_smooth_b.resize(history_.size());
    tr.sigma_smooth_b.resize(history_.size());
    RtsBackwardPass(history_, [&](size_t k, const ErrVec& x_s, const ErrMat& P_s) {
      tr.drift_smooth_b[k] = drift_before_[k] + x_s.segment<3>(kDriftX);
      tr.sigma_smooth_b[k] = P_s.diagonal().segment<3>(kDriftX).cwiseSqrt();
    });
  }

 private:
  /// The segment's static drift along the body vertical, the one direction of the drift a
  /// filter at rest cannot see (it turns only the heading, which velocity does not show): a
  /// scalar measurement on the drift states, once per segment, from the whole segment.
  void VerticalDriftUpdate(size_t segment) {
    const StaticSegmentEstimate& se = segment_drift_[segment];
    if (!se.drift_b.allFinite()) return;
    const Vec3 up_b = vertical_b_[segment];
    const double sigma = SigmaAlong(se, up_b);
    const double z = up_b.dot(se.drift_b - drift_total_b_);
    ErrVec h = ErrVec::Zero(n_);
    h.segment<3>(kDriftX) = up_b;
    const double y = z - h.dot(x_);
    const double S = h.dot(P_ * h) + sigma * sigma;
    const ErrVec K = P_ * h / S;
    x_ += K * y;
    ErrMat IKH = ErrMat::Identity(n_, n_) - K * h.transpose();
    P_ = IKH * P_ * IKH.transpose() + K * (sigma * sigma) * K.transpose();
    P_ = 0.5 * (P_ + P_.transpose());
    ++out_->vertical_drift_updates;
  }

  void Epoch(Strapdown& ins, TimeNs t_ns, const GnssSample* g, const NavState* at,
             bool zupt = false) {
    ErrMat A, Qd;
    prop_.Take(ins, &A, &Qd);
    // Prediction (x is zero after every reset, so x_pred = 0; kept general).
    x_ = A * x_;
    P_ = A * P_ * A.transpose() + Qd;
    P_ = 0.5 * (P_ + P_.transpose());
    ErrVec x_pred;
    if (smooth_) x_pred = x_;
    KalmanTrack& tr = *out_;
    if (g) {
      ++tr.gnss_epochs;
      const Eigen::Vector2d z = (at->v_n - g->v_n).head<2>();
      tr.max_abs_mismatch_mps = std::max(tr.max_abs_mismatch_mps, z.cwiseAbs().maxCoeff());
      const double s = opt_.gnss_sigma_v_mps > 0.0 ? opt_.gnss_sigma_v_mps : g->sigma_v_mps;
      const Eigen::Matrix2d R = Eigen::Matrix2d::Identity() * s * s;
      const InnovationSample in = KalmanVelocityUpdate(z, R, t_ns, P0_, &gate_, &x_, &P_);
      tr.forced_updates = gate_.forced_updates();
      if (in.used) {
        ++tr.updates;
      } else {
        ++tr.rejected;
      }
      tr.innovations.push_back(in);
    }
    if (zupt) {
      // The first update of a segment also brings its static drift along the vertical.
      for (size_t j = 0; j < segments_.size(); ++j)
        if (!segment_used_[j] && segments_[j].from_ns <= t_ns && t_ns <= segments_[j].to_ns) {
          segment_used_[j] = true;
          const Mat3 C_n_b = ins.state().C_n_b();
          vertical_b_[j] = C_n_b.transpose() * Vec3::UnitZ();
          VerticalDriftUpdate(j);
        }
      const Eigen::Vector2d z = ins.state().v_n.head<2>();
      const double s = flight_.stationary.zupt_sigma_mps;
      const Eigen::Matrix2d R = Eigen::Matrix2d::Identity() * s * s;
      const InnovationSample in = KalmanVelocityUpdate(z, R, opt_.GateChi2(), &x_, &P_);
      if (in.used) {
        ++tr.zupt_updates;
      } else {
        ++tr.zupt_rejected;
      }
    }
    if (smooth_) {
      history_.Push(A, Qd, x_pred, x_, P_);
      drift_before_.push_back(drift_total_b_);
    }
    x_filt_last_ = x_;

    // Feedback and reset of what the filter has determined (u_k = x_k on those components,
    // docs/math/kalman.md "Feedback of what is determined"): afterwards those error states are
    // zero; the others are carried in x (and propagated) until they are determined.
    const ErrVec u = FeedbackOf(x_, P_);
    const Vec3 phi_n = u.segment<3>(kPhiE);
    const Vec3 dv_n(u(kDVE), u(kDVN), 0.0);
    if (!phi_n.isZero(0.0) || !dv_n.isZero(0.0)) ins.Correct(phi_n, dv_n);
    drift_total_b_ += u.segment<3>(kDriftX);
    ins.SetGyroDrift(drift_total_b_);
    if (n_ == kMaxStates) {
      accel_bias_total_b_.head<2>() += u.segment<2>(kAccelBiasX);
      ins.SetAccelBias(accel_bias_total_b_);
    }
    x_ -= u;
    if (!x_.isZero(0.0)) ++out_->withheld_epochs;

    tr.t_ns.push_back(t_ns);
    tr.has_measurement.push_back(g != nullptr || zupt);
    tr.drift_b.push_back(drift_total_b_ + x_.segment<3>(kDriftX));
    tr.sigma_b.push_back(P_.diagonal().segment<3>(kDriftX).cwiseSqrt());
    tr.sigma_dv_mps.push_back(P_.diagonal().segment<2>(kDVE).cwiseSqrt());
    tr.sigma_phi_rad.push_back(P_.diagonal().segment<3>(kPhiE).cwiseSqrt());
    last_epoch_ns_ = t_ns;
  }

  /// The part of x fed back into the mechanization: every component except the heading error
  /// or a drift that is not determined now (its sigma beyond the feedback limit and its estimate
  /// within kSignificantSigmas of zero). Injected, such a correction is mostly noise: on a large
  /// prior (a MEMS unit's thousands of deg/h) it turns the mechanization's heading by tens of
  /// degrees before a turn shows it, past the error model's small angles. A significant one is
  /// fed back whatever its sigma (the mechanization's error is then likely larger without it).
  /// The tilt is always fed back: gravity shows it within seconds, and withheld on a real log
  /// (Thor, 3 deg prior) it kept a 5 deg tilt in the mechanization for a minute on the ground.
  /// The deterministic reset leaves P unchanged.
  ErrVec FeedbackOf(const ErrVec& x, const ErrMat& P) const {
    ErrVec u = x;
    if (opt_.feedback != KalmanFeedback::kDetermined) return u;
    auto withhold = [&](int i, double limit2) {
      const bool determined =
          P(i, i) <= limit2 || x(i) * x(i) > kSignificantSigmas * kSignificantSigmas * P(i, i);
      if (!determined) u(i) = 0.0;
    };
    withhold(kPhiU, heading_limit2_);
    for (int i = 0; i < 3; ++i) withhold(kDriftX + i, drift_limit2_);
    return u;
  }

  const Flight& flight_;
  const KalmanOptions& opt_;
  const bool smooth_;
  KalmanTrack* out_;
  const int n_;
  const double heading_limit2_;  ///< feedback: determined, the heading's limit squared (rad^2)
  const double drift_limit2_;    ///< and each drift's (rad^2/s^2)
  ErrorModelPropagator prop_;
  GateLockout gate_;
  ErrMat P0_;  ///< the prior, added back after a gate lock-out
  ErrVec x_, x_filt_last_;
  ErrMat P_;
  Vec3 drift_total_b_ = Vec3::Zero();
  Vec3 accel_bias_total_b_ = Vec3::Zero();
  TimeNs prev_ns_ = 0, last_epoch_ns_ = 0;
  size_t next_gnss_ = 0;
  // Stationary segments: zero-velocity updates and the static drift along the vertical.
  std::vector<StationarySegment> segments_;
  std::vector<StaticSegmentEstimate> segment_drift_;
  std::vector<bool> segment_used_;
  std::vector<Vec3> vertical_b_;
  TimeNs last_zupt_ns_ = std::numeric_limits<TimeNs>::min() / 2;
  // Stored for the RTS pass (compactly: estimators/rts_history.h).
  RtsHistory history_;
  std::vector<Vec3> drift_before_;
};

KalmanTrack RunOnce(const Flight& flight, const KalmanOptions& o, bool smooth) {
  KalmanTrack tr;
  Strapdown ins(flight.initial);
  ClosedLoopFilter filter(flight, o, smooth, &tr);
  RunInertial(flight, ins, &filter);
  filter.Finish();
  return tr;
}

}  // namespace

KalmanTrack RunKalmanClosedLoop(const Flight& flight, const KalmanOptions& o, bool smooth) {
  KalmanTrack tr = RunOnce(flight, o, smooth);
  if (o.feedback != KalmanFeedback::kAuto) return tr;
  const std::string why = KalmanDivergence(tr, o, smooth);
  if (why.empty()) return tr;
  // Feeding back every correction diverged: on a prior far wider than the sensor's real drifts
  // the undetermined corrections were noise that turned the heading (docs/math/kalman.md).
  KalmanOptions det = o;
  det.feedback = KalmanFeedback::kDetermined;
  KalmanTrack tr2 = RunOnce(flight, det, smooth);
  const std::string why2 = KalmanDivergence(tr2, det, smooth);
  if (why2.empty()) {
    tr2.feedback_note = Format(
        "feeding back every correction the filter diverged (%s); it was run again feeding back "
        "only the corrections it had determined (kalman.feedback: auto), and this is that run",
        why.c_str());
    return tr2;
  }
  tr.feedback_note = Format(
      "the filter diverged feeding back every correction (%s) and feeding back only the "
      "determined ones (%s)",
      why.c_str(), why2.c_str());
  return tr;
}

}  // namespace driftlab
