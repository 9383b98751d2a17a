// Strapdown mechanization in the ENU navigation frame (docs/design.md section 3).
//
// Per IMU record (increments over (t_prev, t]):
//  - gyro and accelerometer corrections: dtheta -= drift_b dt, dvel -= accel_bias_b dt;
//  - two-sample (previous-sample) coning and sculling, rotation compensation;
//  - velocity:  v += (I - [zeta x]/2) C_n_b dvel_b + (g_n - (2 w_ie_n + w_en_n) x v + f_c_n) dt,
//    with the mid-interval velocity and position extrapolated from the previous step;
//  - attitude:  q_n_b <- Exp(-(w_in_n + w_c_n) dt) * q_n_b * Exp(phi_b), renormalised;
//  - position by the trapezoid rule; vertical channel free, or damped by a second-order loop
//    on a reference height (GNSS) set with SetHeightReference.
// No allocation per sample.
#pragma once

#include "driftlab/core/flight.h"
#include "driftlab/core/nav_state.h"

namespace driftlab {

class Strapdown {
 public:
  explicit Strapdown(const NavState& initial);

  /// Gyro correction, rad/s, subtracted from every gyro increment (drift_b * dt).
  void SetGyroDrift(const Vec3& drift_b) { drift_b_ = drift_b; }
  const Vec3& gyro_drift() const { return drift_b_; }
  /// Accelerometer correction, m/s^2, subtracted from every velocity increment.
  void SetAccelBias(const Vec3& bias_b) { accel_bias_b_ = bias_b; }
  /// Extra specific force in n (m/s^2) and extra angular rate of the navigation frame in n
  /// (rad/s): the compensation loop's feedback. w_c_n is added to w_in_n in the attitude update,
  /// so a platform error driven by a drift is cancelled when w_c_n = C_n_b drift_b.
  void SetFeedback(const Vec3& f_c_n, const Vec3& w_c_n) {
    f_c_n_ = f_c_n;
    w_c_n_ = w_c_n;
  }

  /// Vertical channel: free, or damped towards a reference height h_ref(t) = h + v_u (t - t_ref).
  void SetVerticalDamping(VerticalMode mode, double time_constant_s);
  void SetHeightReference(TimeNs t_ref_ns, double h_ref_m, double v_u_ref_mps);

  /// Replace the state (closed-loop resets); the coning/sculling memory is kept.
  void Reset(const NavState& state);
  /// Closed-loop correction: rotate the computed frame by phi_n (the estimated platform error,
  /// computed = (I - [phi x]) true) and subtract dv_n from the velocity.
  void Correct(const Vec3& phi_n, const Vec3& dv_n);

  /// Integrate one IMU record up to sample.t_ns.
  void Update(const ImuSample& sample);

  const NavState& state() const { return state_; }
  /// Mean specific force in n over the last step, m/s^2.
  const Vec3& f_n() const { return f_n_; }
  /// Navigation-frame rate w_ie_n + w_en_n at mid-step of the last step, rad/s.
  const Vec3& w_in_n() const { return w_in_n_; }
  /// Corrected body rate over the last step, rad/s.
  const Vec3& w_ib_b() const { return w_ib_b_; }
  const NavState& previous_state() const { return prev_state_; }

 private:
  NavState state_;
  NavState prev_state_;
  Vec3 prev_v_n_;  // velocity one step before state_ (for mid-step extrapolation)
  double prev_lat_rad_, prev_h_m_;
  bool have_prev_increments_ = false;
  Vec3 prev_dtheta_b_ = Vec3::Zero();
  Vec3 prev_dvel_b_ = Vec3::Zero();
  Vec3 drift_b_ = Vec3::Zero();
  Vec3 accel_bias_b_ = Vec3::Zero();
  Vec3 f_c_n_ = Vec3::Zero();
  Vec3 w_c_n_ = Vec3::Zero();
  Vec3 f_n_ = Vec3::Zero();
  Vec3 w_in_n_ = Vec3::Zero();
  Vec3 w_ib_b_ = Vec3::Zero();
  VerticalMode vertical_mode_ = VerticalMode::kFree;
  double k_h_ = 0.0, k_v_ = 0.0;  // loop gains, 1/s and 1/s^2
  bool have_height_ref_ = false;
  TimeNs t_ref_ns_ = 0;
  double h_ref_m_ = 0.0, v_u_ref_mps_ = 0.0;
};

}  // namespace driftlab
