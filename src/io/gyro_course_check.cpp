#include "driftlab/io/gyro_course_check.h"

#include <algorithm>
#include <cmath>

#include "driftlab/core/rotation.h"
#include "driftlab/core/units.h"

namespace driftlab::io {
namespace {

constexpr double kStandardGravityMps2 = 9.80665;

double Course(const GnssSample& g) { return std::atan2(g.v_n.x(), g.v_n.y()); }

/// One window of GNSS intervals: the course change and the gyros' rotation about the vertical.
struct Window {
  double dt_s = 0.0;
  double dchi_rad = 0.0;         ///< GNSS course change, clockwise
  double dpsi_rad = 0.0;         ///< gyro rotation about the vertical, clockwise
  double sigma_chi_rad = 0.0;    ///< course noise of the window (both ends)
  Vec3 dtheta_b = Vec3::Zero();  ///< the gyros' whole rotation vector over the window
};

}  // namespace

GyroCourseFit FitGyroToGnssCourse(const std::vector<ImuSample>& imu,
                                  const std::vector<GnssSample>& gnss,
                                  const GyroCourseCheckOptions& o) {
  // Windows of consecutive GNSS intervals flown above the minimum speed, each at least
  // window_s long: the course signal of a turn grows with the window, its noise does not.
  std::vector<Window> windows;
  Window w;
  size_t start = 0;  // GNSS index opening the current window
  size_t k = 0;      // first IMU sample after the current interval's start
  auto speed = [](const GnssSample& g) { return g.v_n.head<2>().norm(); };
  for (size_t i = 1; i < gnss.size(); ++i) {
    const GnssSample& a = gnss[i - 1];
    const GnssSample& b = gnss[i];
    const double dt = DtSeconds(a.t_ns, b.t_ns);
    if (!(dt > 0.0) || dt > o.max_interval_s || speed(a) < o.min_ground_speed_mps ||
        speed(b) < o.min_ground_speed_mps) {
      w = Window{};
      start = i;
      continue;
    }
    // The gyros over (a, b]: rotation about the specific-force direction (the body's "up" in
    // coordinated flight), divided by the cosine of the bank, which the load factor gives
    // (|f| = g / cos(bank) in a level coordinated turn). An IMU sample belongs to the interval
    // its end time falls in; an interval without one (GNSS faster than the IMU) leaves its
    // rotation to the next interval's sample, in the same window but at its border.
    while (k < imu.size() && imu[k].t_ns <= a.t_ns) ++k;
    Vec3 dtheta = Vec3::Zero(), dvel = Vec3::Zero();
    size_t j = k;
    for (; j < imu.size() && imu[j].t_ns <= b.t_ns; ++j) {
      dtheta += imu[j].dtheta_b;
      dvel += imu[j].dvel_b;
    }
    const double imu_dt =
        j > k ? DtSeconds(k > 0 ? imu[k - 1].t_ns : a.t_ns, imu[j - 1].t_ns) : 0.0;
    if (imu_dt > 0.0 && dvel.norm() > 1e-6) {  // else no IMU sample ends here, or free fall
      const double load_factor =
          std::clamp(dvel.norm() / (kStandardGravityMps2 * imu_dt), 1.0, o.max_load_factor);
      w.dpsi_rad += -dtheta.dot(dvel.normalized()) * load_factor;
    }
    w.dtheta_b += dtheta;
    w.dchi_rad += WrapPi(Course(b) - Course(a));
    w.dt_s += dt;
    if (w.dt_s >= o.window_s) {
      const GnssSample& s = gnss[start];
      w.sigma_chi_rad = std::hypot(s.sigma_v_mps / speed(s), b.sigma_v_mps / speed(b));
      windows.push_back(w);
      w = Window{};
      start = i;
    }
  }

  GyroCourseFit fit;
  // The constant rate about the vertical (gyro bias, Earth rate): the median rate of the
  // windows without a significant course change (robust to the rolls and loops of aerobatics;
  // zero when there are too few: a flight that turns all the time);
  // then the gain from the turning windows.
  std::vector<double> straight_rates;
  for (const Window& x : windows)
    if (std::abs(x.dchi_rad) < 2.0 * x.sigma_chi_rad) straight_rates.push_back(x.dpsi_rad / x.dt_s);
  // The whole rate of the windows with a steady course: a sensor's bias (and the Earth rate)
  // plus what little the attitude moves while the course does not change.
  std::vector<double> steady;
  for (const Window& x : windows)
    if (std::abs(x.dchi_rad) < 2.0 * x.sigma_chi_rad) steady.push_back(x.dtheta_b.norm() / x.dt_s);
  fit.steady_windows = static_cast<int>(steady.size());
  if (!steady.empty()) {
    auto mid = steady.begin() + steady.size() / 2;
    std::nth_element(steady.begin(), mid, steady.end());
    fit.steady_rate_radps = *mid;
  }
  if (static_cast<int>(straight_rates.size()) >= o.min_straight_windows) {
    auto mid = straight_rates.begin() + straight_rates.size() / 2;
    std::nth_element(straight_rates.begin(), mid, straight_rates.end());
    fit.offset_radps = *mid;
  }
  double s_cc = 0.0, s_pc = 0.0, s_pp = 0.0;
  for (const Window& x : windows) {
    if (std::abs(x.dchi_rad) < o.min_turn_sigma * x.sigma_chi_rad ||
        std::abs(x.dchi_rad) < units::DegToRad(o.min_window_course_change_deg))
      continue;
    const double y = x.dpsi_rad - fit.offset_radps * x.dt_s;
    s_cc += x.dchi_rad * x.dchi_rad;
    s_pc += y * x.dchi_rad;
    s_pp += y * y;
    fit.course_change_rad += std::abs(x.dchi_rad);
    ++fit.turning_windows;
  }
  if (fit.turning_windows < 1 || !(s_cc > 0.0)) return fit;
  fit.gain = s_pc / s_cc;
  if (fit.turning_windows > 1) {
    const double ssr = std::max(0.0, s_pp - fit.gain * s_pc);
    fit.gain_sigma = std::sqrt(ssr / (fit.turning_windows - 1) / s_cc);
  }
  // Enough turning to tell a gain of 1 from one of 57.
  fit.conclusive = fit.turning_windows >= o.min_turning_windows &&
                   fit.course_change_rad >= units::DegToRad(o.min_course_change_deg) &&
                   fit.gain_sigma < o.max_gain_sigma;
  return fit;
}

}  // namespace driftlab::io
