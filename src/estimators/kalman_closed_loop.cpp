// Closed loop: the filter drives the mechanization (InsObserver), feeds every estimate back and
// resets the error state (see kalman_track.h for the feedback and its signs).
#include <cmath>

#include "driftlab/core/earth.h"
#include "driftlab/estimators/kalman_rts.h"
#include "driftlab/estimators/kalman_track.h"
#include "driftlab/estimators/kalman_update.h"
#include "driftlab/ins/ins_runner.h"
#include "driftlab/ins/linearized_flight.h"

namespace driftlab {
namespace {

class ClosedLoopFilter : public InsObserver {
 public:
  ClosedLoopFilter(const Flight& f, const KalmanOptions& o, bool smooth, KalmanTrack* out)
      : flight_(f),
        opt_(o),
        smooth_(smooth),
        out_(out),
        n_(o.ErrorModel().num_states()),
        prop_(o.ErrorModel(), o.propagation_interval_s),
        gate_(o.GateChi2(), o.max_gate_lockout_s) {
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
    if (smooth_) {
      A_.reserve(reserve);
      Qd_.reserve(reserve);
      x_pred_.reserve(reserve);
      x_filt_.reserve(reserve);
      P_filt_.reserve(reserve);
      drift_before_.reserve(reserve);
    }
  }

  void OnImu(Strapdown& ins, const ImuSample& s) override {
    prop_.AddImuStep(ins, DtSeconds(prev_ns_, s.t_ns));
    prev_ns_ = s.t_ns;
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
    if (n_ == kMaxStates) tr.accel_bias_b = accel_bias_total_b_;
    if (!smooth_ || x_filt_.empty()) return;
    std::vector<const ErrMat*> A(A_.size()), Qd(Qd_.size());
    for (size_t k = 0; k < A_.size(); ++k) {
      A[k] = &A_[k];
      Qd[k] = &Qd_[k];
    }
    std::vector<ErrVec> x_s;
    std::vector<ErrMat> P_s;
    RtsBackwardPass(A, Qd, x_filt_, P_filt_, x_pred_, &x_s, &P_s);
    tr.drift_smooth_b.resize(x_s.size());
    tr.sigma_smooth_b.resize(x_s.size());
    for (size_t k = 0; k < x_s.size(); ++k) {
      tr.drift_smooth_b[k] = drift_before_[k] + x_s[k].segment<3>(kDriftX);
      tr.sigma_smooth_b[k] = P_s[k].diagonal().segment<3>(kDriftX).cwiseSqrt();
    }
  }

 private:
  void Epoch(Strapdown& ins, TimeNs t_ns, const GnssSample* g, const NavState* at) {
    ErrMat A, Qd;
    prop_.Take(ins, &A, &Qd);
    // Prediction (x is zero after every reset, so x_pred = 0; kept general).
    x_ = A * x_;
    P_ = A * P_ * A.transpose() + Qd;
    P_ = 0.5 * (P_ + P_.transpose());
    if (smooth_) {
      A_.push_back(A);
      Qd_.push_back(Qd);
      x_pred_.push_back(x_);
    }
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
    if (smooth_) {
      x_filt_.push_back(x_);
      P_filt_.push_back(P_);
      drift_before_.push_back(drift_total_b_);
    }
    x_filt_last_ = x_;

    // Feedback and reset (u_k = x_k): afterwards the error state is zero.
    const Vec3 phi_n = x_.segment<3>(kPhiE);
    const Vec3 dv_n(x_(kDVE), x_(kDVN), 0.0);
    if (!phi_n.isZero(0.0) || !dv_n.isZero(0.0)) ins.Correct(phi_n, dv_n);
    drift_total_b_ += x_.segment<3>(kDriftX);
    ins.SetGyroDrift(drift_total_b_);
    if (n_ == kMaxStates) {
      accel_bias_total_b_.head<2>() += x_.segment<2>(kAccelBiasX);
      ins.SetAccelBias(accel_bias_total_b_);
    }
    x_.setZero();

    tr.t_ns.push_back(t_ns);
    tr.has_measurement.push_back(g != nullptr);
    tr.drift_b.push_back(drift_total_b_);
    tr.sigma_b.push_back(P_.diagonal().segment<3>(kDriftX).cwiseSqrt());
    tr.sigma_dv_mps.push_back(P_.diagonal().segment<2>(kDVE).cwiseSqrt());
    tr.sigma_phi_rad.push_back(P_.diagonal().segment<3>(kPhiE).cwiseSqrt());
    last_epoch_ns_ = t_ns;
  }

  const Flight& flight_;
  const KalmanOptions& opt_;
  const bool smooth_;
  KalmanTrack* out_;
  const int n_;
  ErrorModelPropagator prop_;
  GateLockout gate_;
  ErrMat P0_;  ///< the prior, added back after a gate lock-out
  ErrVec x_, x_filt_last_;
  ErrMat P_;
  Vec3 drift_total_b_ = Vec3::Zero();
  Vec3 accel_bias_total_b_ = Vec3::Zero();
  TimeNs prev_ns_ = 0, last_epoch_ns_ = 0;
  size_t next_gnss_ = 0;
  // Stored for the RTS pass.
  std::vector<ErrMat> A_, Qd_, P_filt_;
  std::vector<ErrVec> x_pred_, x_filt_;
  std::vector<Vec3> drift_before_;
};

}  // namespace

KalmanTrack RunKalmanClosedLoop(const Flight& flight, const KalmanOptions& o, bool smooth) {
  KalmanTrack tr;
  Strapdown ins(flight.initial);
  ClosedLoopFilter filter(flight, o, smooth, &tr);
  RunInertial(flight, ins, &filter);
  filter.Finish();
  return tr;
}

}  // namespace driftlab
