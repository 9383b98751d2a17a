#include "driftlab/estimators/manoeuvre_detector.h"

#include <algorithm>
#include <cmath>

#include "driftlab/core/units.h"

namespace driftlab {

ManoeuvreSignals SignalsFrom(const Strapdown& ins, const Vec3& w_c_n) {
  const NavState& s = ins.state();
  ManoeuvreSignals out;
  // w_nb_b = w_ib_b - C_b_n (w_in_n + w_c_n) (w_in_n at the last step's mid-point): the rate the
  // attitude update integrates, Strapdown: q_n_b <- Exp(-(w_in_n + w_c_n) dt) q_n_b Exp(phi_b).
  out.w_nb_b = ins.w_ib_b() - s.q_n_b.conjugate() * (ins.w_in_n() + w_c_n);
  // a_n = f_n + g_n - (2 w_ie_n + w_en_n) x v_n; gravity is vertical, so only the Coriolis and
  // transport terms remain in the horizontal part. 2 w_in_n = 2 w_ie_n + 2 w_en_n stands in for
  // 2 w_ie_n + w_en_n (no trigonometry per step): off by w_en_n x v_n, about V^2 / R
  // (4e-4 m/s^2 at 50 m/s, 0.01 m/s^2 at 250 m/s, against thresholds of tenths of m/s^2).
  const Vec3 a_n = ins.f_n() - (2.0 * ins.w_in_n()).cross(s.v_n);
  out.a_h_n = a_n.head<2>();
  return out;
}

ManoeuvreDetector::ManoeuvreDetector(const ManoeuvreOptions& options)
    : o_(options),
      rate_on_(units::DegToRad(options.turn_rate_on_deg_s)),
      rate_off_(units::DegToRad(options.turn_rate_off_deg_s)) {}

bool ManoeuvreDetector::Update(TimeNs t_ns, double dt_s, const ManoeuvreSignals& s) {
  if (!o_.enabled) return false;
  if (o_.filter_tau_s <= 0.0) {
    w_f_ = s.w_nb_b;
    a_f_ = s.a_h_n;
  } else {
    // First-order low-pass from rest, exact for a signal held over the step:
    // x += (1 - e^{-dt/tau}) (u - x).
    if (dt_s != k_dt_s_) {  // the IMU step is nearly always the same: exp once
      k_dt_s_ = dt_s;
      k_ = 1.0 - std::exp(-std::max(dt_s, 0.0) / o_.filter_tau_s);
    }
    const double k = k_;
    w_f_ += k * (s.w_nb_b - w_f_);
    a_f_ += k * (s.a_h_n - a_f_);
  }
  const double rate = w_f_.norm(), accel = a_f_.norm();
  if (!in_manoeuvre_) {
    if (rate > rate_on_ || accel > o_.horiz_accel_on_mps2) {
      in_manoeuvre_ = true;
      intervals_.push_back({t_ns, t_ns});
    }
  } else if (rate <= rate_off_ && accel <= o_.horiz_accel_off_mps2) {
    in_manoeuvre_ = false;
    intervals_.back().end_ns = t_ns;
  }
  return in_manoeuvre_;
}

void ManoeuvreDetector::Finish(TimeNs t_end_ns) {
  if (in_manoeuvre_ && !intervals_.empty()) intervals_.back().end_ns = t_end_ns;
}

}  // namespace driftlab
