#include "driftlab/ins/strapdown.h"

#include <cmath>

#include "driftlab/core/earth.h"
#include "driftlab/core/units.h"

namespace driftlab {

Strapdown::Strapdown(const NavState& initial)
    : state_(initial),
      prev_state_(initial),
      prev_v_n_(initial.v_n),
      prev_lat_rad_(initial.lat_rad),
      prev_h_m_(initial.h_m) {}

void Strapdown::SetVerticalDamping(VerticalMode mode, double time_constant_s) {
  vertical_mode_ = mode;
  if (mode == VerticalMode::kDamped) {
    // Critically damped second-order loop with natural frequency 1/tau.
    const double w0 = 1.0 / time_constant_s;
    k_h_ = 2.0 * w0;
    k_v_ = w0 * w0;
  }
}

void Strapdown::SetHeightReference(TimeNs t_ref_ns, double h_ref_m, double v_u_ref_mps) {
  have_height_ref_ = true;
  t_ref_ns_ = t_ref_ns;
  h_ref_m_ = h_ref_m;
  v_u_ref_mps_ = v_u_ref_mps;
}

void Strapdown::Reset(const NavState& state) {
  state_ = state;
  prev_v_n_ = state.v_n;
  prev_lat_rad_ = state.lat_rad;
  prev_h_m_ = state.h_m;
}

void Strapdown::Correct(const Vec3& phi_n, const Vec3& dv_n) {
  state_.q_n_b = (QuatExp(phi_n) * state_.q_n_b).normalized();
  state_.v_n -= dv_n;
  prev_v_n_ -= dv_n;
}

void Strapdown::Update(const ImuSample& s) {
  const double dt = DtSeconds(state_.t_ns, s.t_ns);
  const Vec3 dtheta = s.dtheta_b - drift_b_ * dt;
  const Vec3 dvel = s.dvel_b - accel_bias_b_ * dt;

  Vec3 phi_b = dtheta;
  Vec3 dvel_b = dvel + 0.5 * dtheta.cross(dvel);
  if (have_prev_increments_) {
    phi_b += prev_dtheta_b_.cross(dtheta) / 12.0;
    dvel_b += (prev_dtheta_b_.cross(dvel) + prev_dvel_b_.cross(dtheta)) / 12.0;
  }
  prev_dtheta_b_ = dtheta;
  prev_dvel_b_ = dvel;
  have_prev_increments_ = true;

  // Mid-interval navigation quantities, extrapolated from the last two states.
  const Vec3 v_mid = 1.5 * state_.v_n - 0.5 * prev_v_n_;
  const double lat_mid = 1.5 * state_.lat_rad - 0.5 * prev_lat_rad_;
  const double h_mid = 1.5 * state_.h_m - 0.5 * prev_h_m_;
  const Vec3 w_ie_n = earth::EarthRateN(lat_mid);
  const Vec3 w_en_n = earth::TransportRateN(v_mid, lat_mid, h_mid);
  w_in_n_ = w_ie_n + w_en_n;
  const Vec3 zeta = w_in_n_ * dt;

  const Mat3 C_n_b = state_.q_n_b.toRotationMatrix();
  const Vec3 dv_sf_n = C_n_b * dvel_b - 0.5 * zeta.cross(C_n_b * dvel_b);
  const Vec3 g_n(0.0, 0.0, -earth::NormalGravity(lat_mid, h_mid));
  Vec3 a_n = g_n - (2.0 * w_ie_n + w_en_n).cross(v_mid) + f_c_n_;

  // Vertical damping on the height mismatch at mid-step.
  double dh_corr = 0.0;
  if (vertical_mode_ == VerticalMode::kDamped && have_height_ref_) {
    const TimeNs t_mid = state_.t_ns + (s.t_ns - state_.t_ns) / 2;
    const double h_ref = h_ref_m_ + v_u_ref_mps_ * DtSeconds(t_ref_ns_, t_mid);
    const double dh = h_mid - h_ref;
    a_n.z() -= k_v_ * dh;
    dh_corr = -k_h_ * dh * dt;
  }

  prev_state_ = state_;
  prev_v_n_ = state_.v_n;
  prev_lat_rad_ = state_.lat_rad;
  prev_h_m_ = state_.h_m;

  const Vec3 v_new = state_.v_n + dv_sf_n + a_n * dt;
  const Vec3 v_avg = 0.5 * (state_.v_n + v_new);
  const double h_new = state_.h_m + v_avg.z() * dt + dh_corr;
  const double h_avg = 0.5 * (state_.h_m + h_new);
  const double lat_new_guess = state_.lat_rad;
  const earth::Radii r0 = earth::RadiiAt(lat_new_guess);
  const double lat_new = state_.lat_rad + v_avg.y() / (r0.R_M + h_avg) * dt;
  const double lat_avg = 0.5 * (state_.lat_rad + lat_new);
  const earth::Radii r = earth::RadiiAt(lat_avg);
  const double lat_final = state_.lat_rad + v_avg.y() / (r.R_M + h_avg) * dt;
  const double lon_new =
      state_.lon_rad +
      v_avg.x() / ((r.R_N + h_avg) * std::cos(0.5 * (state_.lat_rad + lat_final))) * dt;

  const Quat q_nav = QuatExp(-(w_in_n_ + w_c_n_) * dt);
  state_.q_n_b = (q_nav * state_.q_n_b * QuatExp(phi_b)).normalized();
  state_.v_n = v_new;
  state_.h_m = h_new;
  state_.lat_rad = lat_final;
  state_.lon_rad = lon_new;
  state_.t_ns = s.t_ns;

  f_n_ = dt > 0.0 ? Vec3(dv_sf_n / dt) : Vec3::Zero();
  w_ib_b_ = dt > 0.0 ? Vec3(dtheta / dt) : Vec3::Zero();
}

}  // namespace driftlab
