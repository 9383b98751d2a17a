// Manoeuvre detection for the compensation loop (method 2): the paper sets K1 = 0 in
// manoeuvres, where the GNSS velocity (late by its latency, and compared through an attitude
// whose heading error couples into the velocity through the horizontal specific force) is no
// good reference for the Schuler loop.
//
// Signals, from the mechanization after every IMU step:
//   turn rate   |w_nb_b|, w_nb_b = w_ib_b - C_n_b^T (w_in_n + w_c_n): the rate of the computed
//               attitude relative to n (turns, roll-ins and pull-ups alike), rad/s. With the
//               loop's rate feedback w_c_n included, the horizontal gyro drift the loop has
//               already estimated does not read as a turn;
//   horizontal acceleration |a_h|, a_n = f_n + g_n - (2 w_ie_n + w_en_n) x v_n, its E and N
//               components, m/s^2 (with 2 w_in_n for the rate term: off by V^2/R).
// Both vectors are low-passed (first order, filter_tau_s, starting from rest) before their norms
// are compared with the thresholds. Hysteresis: a manoeuvre starts when either norm exceeds its
// `on` threshold and ends when both are at or below their `off` thresholds. Settling after a
// manoeuvre is the compensation estimator's business (it also settles after outages and the start).
#pragma once

#include <utility>
#include <vector>

#include "driftlab/core/time.h"
#include "driftlab/estimators/compensation_options.h"
#include "driftlab/ins/strapdown.h"

namespace driftlab {

struct ManoeuvreSignals {
  Vec3 w_nb_b = Vec3::Zero();                       ///< rad/s
  Eigen::Vector2d a_h_n = Eigen::Vector2d::Zero();  ///< [a_E, a_N], m/s^2
};

/// The detector's inputs from the mechanization's last step; w_c_n is the rate feedback that
/// was applied over it (zero without a loop).
ManoeuvreSignals SignalsFrom(const Strapdown& ins, const Vec3& w_c_n);

/// One detected manoeuvre [start_ns, end_ns) (end = the step at which it was declared over).
struct ManoeuvreInterval {
  TimeNs start_ns = 0;
  TimeNs end_ns = 0;
  double DurationS() const { return DtSeconds(start_ns, end_ns); }
};

class ManoeuvreDetector {
 public:
  explicit ManoeuvreDetector(const ManoeuvreOptions& options);

  /// One step ending at t_ns of length dt_s. Returns whether the vehicle is in a manoeuvre.
  bool Update(TimeNs t_ns, double dt_s, const ManoeuvreSignals& s);
  /// Close a manoeuvre still open at the end of the data (its end is t_end_ns).
  void Finish(TimeNs t_end_ns);

  bool in_manoeuvre() const { return in_manoeuvre_; }
  /// The low-passed norms the thresholds are compared with.
  double turn_rate_radps() const { return w_f_.norm(); }
  double horiz_accel_mps2() const { return a_f_.norm(); }
  const std::vector<ManoeuvreInterval>& intervals() const { return intervals_; }

 private:
  ManoeuvreOptions o_;
  double rate_on_, rate_off_;  // rad/s
  bool in_manoeuvre_ = false;
  double k_dt_s_ = -1.0, k_ = 0.0;  // low-pass gain for the last step length
  Vec3 w_f_ = Vec3::Zero();
  Eigen::Vector2d a_f_ = Eigen::Vector2d::Zero();
  std::vector<ManoeuvreInterval> intervals_;
};

}  // namespace driftlab
