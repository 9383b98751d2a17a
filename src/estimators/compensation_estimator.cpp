#include "driftlab/estimators/compensation_estimator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "driftlab/core/earth.h"
#include "driftlab/core/input_error.h"
#include "driftlab/core/units.h"
#include "driftlab/estimators/manoeuvre_detector.h"
#include "driftlab/ins/error_model.h"
#include "driftlab/ins/ins_runner.h"

namespace driftlab {

double CompensationK2(double k1_per_s, double gravity_mps2) {
  return k1_per_s * k1_per_s / (2.0 * gravity_mps2);
}

namespace {

/// Weighted batch means of the usable (x, y) drift samples. Batches never span a gap; a batch
/// closes when it covers batch_s, and a partial batch at the end of a segment is kept if it
/// covers at least half of batch_s. var(mean) ~ nb/(nb-1) sum w_i^2 (m_i - m)^2 / (sum w_i)^2.
class BatchMeans {
 public:
  explicit BatchMeans(double batch_s) : batch_ns_(SecondsToNs(batch_s)) {}

  void Add(TimeNs t_ns, const Eigen::Vector2d& x) {
    if (n_ == 0) t_first_ns_ = t_ns;
    t_last_ns_ = t_ns;
    sum_ += x;
    ++n_;
    if (t_last_ns_ - t_first_ns_ >= batch_ns_) Close();
  }
  /// End of a usable segment.
  void Break() {
    if (n_ > 0 && 2 * (t_last_ns_ - t_first_ns_) >= batch_ns_) Close();
    Reset();
  }
  int num_batches() const { return static_cast<int>(means_.size()); }
  /// Standard error of the weighted batch mean per axis; NaN with fewer than two batches.
  Eigen::Vector2d StandardError() const {
    const int nb = num_batches();
    if (nb < 2) return Eigen::Vector2d::Constant(kNaN);
    double w_sum = 0.0;
    Eigen::Vector2d m = Eigen::Vector2d::Zero();
    for (int i = 0; i < nb; ++i) {
      w_sum += weights_[i];
      m += weights_[i] * means_[i];
    }
    m /= w_sum;
    Eigen::Vector2d s = Eigen::Vector2d::Zero();
    for (int i = 0; i < nb; ++i) s += (weights_[i] * (means_[i] - m)).cwiseAbs2();
    return (s * (static_cast<double>(nb) / (nb - 1))).cwiseSqrt() / w_sum;
  }

 private:
  void Close() {
    means_.push_back(sum_ / static_cast<double>(n_));
    weights_.push_back(static_cast<double>(n_));
    Reset();
  }
  void Reset() {
    sum_.setZero();
    n_ = 0;
  }
  TimeNs batch_ns_;
  TimeNs t_first_ns_ = 0, t_last_ns_ = 0;
  Eigen::Vector2d sum_ = Eigen::Vector2d::Zero();
  long n_ = 0;
  std::vector<Eigen::Vector2d> means_;
  std::vector<double> weights_;
};

/// Exponentially weighted mean with a warm-up: the plain mean until the samples span tau, then
/// x += (1 - e^{-dt/tau}) (u - x).
template <int N>
class Ewma {
 public:
  using V = Eigen::Matrix<double, N, 1>;
  explicit Ewma(double tau_s) : tau_s_(tau_s) {}
  void Add(TimeNs t_ns, const V& u) {
    ++n_;
    const double k_mean = 1.0 / static_cast<double>(n_);
    const double k_exp = n_ > 1 ? 1.0 - std::exp(-DtSeconds(t_prev_ns_, t_ns) / tau_s_) : 1.0;
    x_ += std::max(k_mean, k_exp) * (u - x_);
    t_prev_ns_ = t_ns;
  }
  bool empty() const { return n_ == 0; }
  const V& value() const { return x_; }

 private:
  double tau_s_;
  long n_ = 0;
  TimeNs t_prev_ns_ = 0;
  V x_ = V::Zero();
};

/// Median interval between GNSS epochs, s (0 with fewer than two epochs).
double MedianGnssIntervalS(const std::vector<GnssSample>& gnss) {
  if (gnss.size() < 2) return 0.0;
  std::vector<TimeNs> d;
  d.reserve(gnss.size() - 1);
  for (size_t i = 1; i < gnss.size(); ++i) d.push_back(gnss[i].t_ns - gnss[i - 1].t_ns);
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return NsToSeconds(d[d.size() / 2]);
}

/// The loop itself: rides in the mechanization through the InsObserver hooks.
class CompensationLoop : public InsObserver {
 public:
  CompensationLoop(const Flight& flight, const CompensationOptions& options, DriftEstimate* out)
      : o_(options),
        out_(out),
        detector_(options.manoeuvre),
        batches_(options.batch_s),
        hold_raw_b_(options.hold_tau_s),
        hold_f_n_(options.hold_tau_s) {
    gravity_mps2_ = earth::NormalGravity(flight.initial.lat_rad, flight.initial.h_m);
    k1_ = o_.k1_per_s;
    k2_ = CompensationK2(k1_, gravity_mps2_);
    const double median_s = MedianGnssIntervalS(flight.gnss);
    gap_s_ = o_.gnss_gap_s > 0.0 ? o_.gnss_gap_s : (median_s > 0.0 ? 3.0 * median_s : 1e9);
    gap_ns_ = SecondsToNs(std::min(gap_s_, 1e9));
    settle_ns_ = SecondsToNs(o_.settle_s);
    history_period_ns_ = std::max<TimeNs>(1, SecondsToNs(1.0 / o_.history_rate_hz));
    t_prev_ns_ = t0_ns_ = flight.initial.t_ns;
    t_last_gnss_ns_ = flight.initial.t_ns;
    next_history_ns_ = flight.initial.t_ns;
    out_->history.reserve(static_cast<size_t>(flight.DurationS() * o_.history_rate_hz) + 2);
    out_->diagnostics.innovations.reserve(flight.gnss.size());
  }

  void OnImu(Strapdown& ins, const ImuSample& s) override {
    // Rows for the grid times up to the previous step, with the state after its GNSS epochs.
    EmitHistory(t_prev_ns_);
    const double dt = DtSeconds(t_prev_ns_, s.t_ns);
    t_prev_ns_ = s.t_ns;

    const bool manoeuvre =
        o_.manoeuvre.enabled && detector_.Update(s.t_ns, dt, SignalsFrom(ins, w_c_n_));
    const bool outage = s.t_ns - t_last_gnss_ns_ > gap_ns_;
    if (outage && !in_outage_) {
      in_outage_ = true;
      ++outages_;
      outage_start_ns_ = t_last_gnss_ns_;
    }
    if ((manoeuvre || outage) && closed_) Open(ins);
    if (!closed_ && o_.open_loop == OpenLoopFeedback::kHold) ApplyHeldFeedback(ins);
  }

  void OnGnss(Strapdown& ins, const GnssSample& g, const NavState& at) override {
    ++out_->diagnostics.gnss_epochs;
    if (in_outage_) {
      in_outage_ = false;
      outage_s_ += DtSeconds(outage_start_ns_, g.t_ns);
    }
    t_last_gnss_ns_ = g.t_ns;
    // dV = V_INS - V_GNSS at the GNSS time of validity (eq. 2).
    const Eigen::Vector2d dv = at.v_n.head<2>() - g.v_n.head<2>();
    InnovationSample inn;
    inn.t_ns = g.t_ns;
    inn.innov_e_mps = dv.x();
    inn.innov_n_mps = dv.y();
    inn.used = !detector_.in_manoeuvre();
    out_->diagnostics.innovations.push_back(inn);
    if (detector_.in_manoeuvre()) {
      ++out_->diagnostics.rejected;
      if (o_.open_loop == OpenLoopFeedback::kK1Zero) {
        // The paper's K1 = 0 with K2 still running: w_E = -K2 dVN, w_N = K2 dVE, f_c = 0.
        w_c_n_ = Vec3(-k2_ * dv.y(), k2_ * dv.x(), 0.0);
        ins.SetFeedback(Vec3::Zero(), w_c_n_);
      }
      return;
    }
    if (!closed_) {
      closed_ = true;
      t_closed_ns_ = g.t_ns;
    }
    ++out_->diagnostics.updates;

    // Eq. 3: f_E = -K1 dVE, f_N = -K1 dVN; w_E = -K2 dVN, w_N = K2 dVE. Held until the next epoch.
    const Vec3 f_c_n(-k1_ * dv.x(), -k1_ * dv.y(), 0.0);
    const Vec3 w_c_n(-k2_ * dv.y(), k2_ * dv.x(), 0.0);
    ins.SetFeedback(f_c_n, w_c_n);
    w_c_n_ = w_c_n;

    // The loop's drift estimate: drift_b = P^T w_c_n (x, y; z is not observed).
    const Mat3 P = DriftProjectionMatrix(o_.projection, at.C_n_b());
    const Eigen::Vector2d d_b = (P.transpose() * w_c_n).head<2>();
    raw_b_ = d_b;
    have_raw_ = true;
    // What the loop holds while it is open (kHold).
    hold_raw_b_.Add(g.t_ns, d_b);
    hold_f_n_.Add(g.t_ns, f_c_n.head<2>());

    if (g.t_ns - t_closed_ns_ >= settle_ns_) {
      sum_b_ += d_b;
      ++n_usable_;
      // How a heading error Phi_U enters this sample: Omega cos(lat) Phi_U on the east-channel
      // rate feedback, i.e. P^T e_E per radian (see HeadingErrorSigma).
      const Eigen::Vector2d u = (P.transpose() * Vec3::UnitX()).head<2>();
      sum_u_ += u;
      sum_tu_ += DtSeconds(t0_ns_, g.t_ns) * u;
      batches_.Add(g.t_ns, d_b);
      dv_sq_sum_ += dv.squaredNorm();
    }
  }

  void Finish(const Flight& flight) {
    const TimeNs t_end = flight.imu.empty() ? flight.initial.t_ns : flight.imu.back().t_ns;
    EmitHistory(t_end);
    detector_.Finish(t_end);
    batches_.Break();
    if (in_outage_) outage_s_ += DtSeconds(outage_start_ns_, t_end);

    DriftEstimate& e = *out_;
    EstimatorDiagnostics& d = e.diagnostics;
    const Eigen::Vector2d se = batches_.StandardError();
    const Eigen::Vector2d heading_se = HeadingErrorSigma(flight);
    if (n_usable_ > 0) {
      const Eigen::Vector2d m = sum_b_ / static_cast<double>(n_usable_);
      e.drift_b = Vec3(m.x(), m.y(), kNaN);
      e.sigma_b = Vec3(se.x(), se.y(), kNaN);
    }
    double manoeuvre_s = 0.0;
    for (const ManoeuvreInterval& iv : detector_.intervals()) manoeuvre_s += iv.DurationS();
    const double median_s = MedianGnssIntervalS(flight.gnss);
    const double r_m = earth::kA;
    const double w0 = std::sqrt(gravity_mps2_ * (k2_ + 1.0 / r_m));
    d.figures = {
        {"k1_per_s", k1_},
        {"k2_per_m", k2_},
        {"gravity_mps2", gravity_mps2_},
        {"damping", k1_ / (2.0 * w0)},
        {"envelope_time_constant_s", 2.0 / k1_},
        {"natural_period_s", 2.0 * units::kPi / w0},
        {"settle_s", o_.settle_s},
        {"gnss_gap_s", gap_s_},
        {"manoeuvres", static_cast<double>(detector_.intervals().size())},
        {"manoeuvre_s", manoeuvre_s},
        {"outages", static_cast<double>(outages_)},
        {"outage_s", outage_s_},
        {"usable_epochs", static_cast<double>(n_usable_)},
        {"usable_s", static_cast<double>(n_usable_) * median_s},
        {"batches", static_cast<double>(batches_.num_batches())},
        {"batch_s", o_.batch_s},
        {"usable_dv_rms_mps",
         n_usable_ > 0 ? std::sqrt(dv_sq_sum_ / static_cast<double>(n_usable_)) : kNaN},
        {"noise_sigma_x_deg_per_h", se.x() * units::kRadPerSecToDegPerHour},
        {"noise_sigma_y_deg_per_h", se.y() * units::kRadPerSecToDegPerHour},
        {"heading_sigma_x_deg_per_h", heading_se.x() * units::kRadPerSecToDegPerHour},
        {"heading_sigma_y_deg_per_h", heading_se.y() * units::kRadPerSecToDegPerHour},
    };
    d.notes.push_back(
        "z drift: not observed by the horizontal Schuler loop (reported as NaN, not 0)");
    // Omega cos(lat) x 1 deg of heading error, in deg/h.
    const double per_deg = earth::kOmegaIe * std::cos(flight.initial.lat_rad) * units::kDegToRad *
                           units::kRadPerSecToDegPerHour;
    char lat_buf[160];
    std::snprintf(lat_buf, sizeof lat_buf, "%.3f deg/h per degree at %.2f deg latitude", per_deg,
                  units::RadToDeg(flight.initial.lat_rad));
    d.notes.push_back(
        "sigma: the batch-means standard error over " + std::to_string(batches_.num_batches()) +
        " batches of " + Fmt(o_.batch_s) +
        " s (the noise of the loop output). Not in it: the bias a heading error Phi_U puts on "
        "the east-channel rate feedback, Omega cos(lat) Phi_U (" +
        lat_buf +
        "); heading_sigma_x/y_deg_per_h give its 1-sigma from the flight model (initial heading "
        "sigma " +
        Fmt(flight.model.heading_sigma_deg) + " deg growing with a z drift of sigma " +
        Fmt(flight.model.drift_sigma_deg_per_h) +
        " deg/h, which the loop cannot see), and the verdict says when it dominates");
    if (n_usable_ == 0)
      d.notes.push_back("no usable epochs (all in manoeuvres, outages or settling): no estimate");
    else if (batches_.num_batches() < 2)
      d.notes.push_back("fewer than two batches: no standard error");
    if (manoeuvre_s > 0.5 * flight.DurationS()) {
      d.notes.push_back(
          "manoeuvres cover " + Fmt(std::round(100.0 * manoeuvre_s / flight.DurationS())) +
          " % of the flight. Until the loop has closed the turn-rate signal carries the whole "
          "gyro drift (MEMS: often above 1 deg/s); for such flights raise "
          "compensation.manoeuvre thresholds and k1_per_s (standing tilt = 2 drift / K1)");
    }
    if (o_.projection == DriftProjection::kHeadingOnly)
      d.notes.push_back("projection heading_only: the paper's level-flight C_n_b = Rz(-H)");

    const Vec3 dd = e.drift_b * units::kRadPerSecToDegPerHour;
    const Vec3 ss = e.sigma_b * units::kRadPerSecToDegPerHour;
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "compensation loop K1 = %.3g 1/s, K2 = %.3g 1/m: drift x %.4f +/- %.4f, y %.4f "
                  "+/- %.4f deg/h (z not observed); %ld usable epochs, %zu manoeuvres (%.0f s), "
                  "%d outages (%.0f s)",
                  k1_, k2_, dd.x(), ss.x(), dd.y(), ss.y(), n_usable_, detector_.intervals().size(),
                  manoeuvre_s, outages_, outage_s_);
    e.summary = buf;
  }

 private:
  static std::string Fmt(double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", x);
    return b;
  }

  /// The 1-sigma of the drift estimate's bias from the heading error, per body axis x, y.
  /// Phi_U(t) = Phi_U0 + w_z t, with Phi_U0 and the z drift w_z independent, zero-mean, of the
  /// flight model's sigmas. The estimate averages Omega cos(lat) Phi_U(t_k) u_k over the usable
  /// epochs (u_k = P^T e_E), so its bias is Omega cos(lat) (Phi_U0 mean(u) + w_z mean(t u)).
  Eigen::Vector2d HeadingErrorSigma(const Flight& flight) const {
    if (n_usable_ == 0) return Eigen::Vector2d::Constant(kNaN);
    const double n = static_cast<double>(n_usable_);
    const double g = earth::kOmegaIe * std::cos(flight.initial.lat_rad);
    const double s_psi = flight.model.heading_sigma_deg * units::kDegToRad;
    const double s_wz = flight.model.drift_sigma_deg_per_h * units::kDegPerHourToRadPerSec;
    const Eigen::Vector2d a = sum_u_ / n, b = sum_tu_ / n;
    return (g * (s_psi * s_psi * a.cwiseAbs2() + s_wz * s_wz * b.cwiseAbs2()).cwiseSqrt());
  }

  void Open(Strapdown& ins) {
    closed_ = false;
    batches_.Break();
    switch (o_.open_loop) {
      case OpenLoopFeedback::kHold:
        break;  // ApplyHeldFeedback, every IMU step
      case OpenLoopFeedback::kZero:
        w_c_n_.setZero();
        ins.SetFeedback(Vec3::Zero(), w_c_n_);
        break;
      case OpenLoopFeedback::kK1Zero:
        ins.SetFeedback(Vec3::Zero(), w_c_n_);  // K1 = 0; w_c held until a GNSS epoch
        break;
    }
  }

  /// kHold: w_c_n = P(C_n_b) d_hold_b with the current attitude, f_c_n = its recent mean.
  void ApplyHeldFeedback(Strapdown& ins) {
    if (hold_f_n_.empty()) {
      ins.SetFeedback(Vec3::Zero(), Vec3::Zero());
      w_c_n_.setZero();
      return;
    }
    const Eigen::Vector2d d_b = n_usable_ > 0
                                    ? Eigen::Vector2d(sum_b_ / static_cast<double>(n_usable_))
                                    : hold_raw_b_.value();
    const Mat3 P = DriftProjectionMatrix(o_.projection, ins.state().C_n_b());
    w_c_n_ = P * Vec3(d_b.x(), d_b.y(), 0.0);
    const Eigen::Vector2d f = hold_f_n_.value();
    ins.SetFeedback(Vec3(f.x(), f.y(), 0.0), w_c_n_);
  }

  void EmitHistory(TimeNs t_ns) {
    if (next_history_ns_ > t_ns) return;
    DriftHistorySample h;
    h.t_ns = t_ns;
    if (closed_) {
      if (o_.history == CompensationHistory::kRaw) {
        if (have_raw_) h.drift_b = Vec3(raw_b_.x(), raw_b_.y(), kNaN);
      } else if (n_usable_ > 0) {
        const Eigen::Vector2d m = sum_b_ / static_cast<double>(n_usable_);
        const Eigen::Vector2d se = batches_.StandardError();
        h.drift_b = Vec3(m.x(), m.y(), kNaN);
        h.sigma_b = Vec3(se.x(), se.y(), kNaN);
      }
    }
    out_->history.push_back(h);
    // Next grid time strictly after t_ns.
    next_history_ns_ += ((t_ns - next_history_ns_) / history_period_ns_ + 1) * history_period_ns_;
  }

  CompensationOptions o_;
  DriftEstimate* out_;
  ManoeuvreDetector detector_;
  BatchMeans batches_;
  double gravity_mps2_ = 9.81, k1_ = 0.1, k2_ = 0.0;
  double gap_s_ = 0.0;
  TimeNs gap_ns_ = 0, settle_ns_ = 0, history_period_ns_ = 1;
  TimeNs t_prev_ns_ = 0, t_last_gnss_ns_ = 0, next_history_ns_ = 0;
  bool closed_ = false;
  TimeNs t_closed_ns_ = 0;
  bool in_outage_ = false;
  int outages_ = 0;
  TimeNs outage_start_ns_ = 0;
  double outage_s_ = 0.0;
  Vec3 w_c_n_ = Vec3::Zero();  // the rate feedback in force
  Eigen::Vector2d raw_b_ = Eigen::Vector2d::Zero();
  bool have_raw_ = false;
  Ewma<2> hold_raw_b_;  // body-frame estimate, until there is a running mean
  Ewma<2> hold_f_n_;    // f_c, E and N
  Eigen::Vector2d sum_b_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d sum_u_ = Eigen::Vector2d::Zero(), sum_tu_ = Eigen::Vector2d::Zero();
  long n_usable_ = 0;
  TimeNs t0_ns_ = 0;
  double dv_sq_sum_ = 0.0;
};

}  // namespace

DriftEstimate CompensationEstimator::Run(const Flight& flight) {
  std::string why;
  if (!options_.Validate(&why)) throw InputError("compensation", why);
  if (flight.imu.empty()) throw InputError("compensation", "the flight has no IMU records");
  DriftEstimate e;
  e.method = name();
  Strapdown ins(flight.initial);
  CompensationLoop loop(flight, options_, &e);
  RunInertial(flight, ins, &loop);
  loop.Finish(flight);
  return e;
}

}  // namespace driftlab
